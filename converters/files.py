"""Writing outputs so that nobody sees half of one, and nothing a user put in a folder is lost.

Every file and folder the tools write goes through here: a file is written under a temporary name beside
it and renamed over it (`replace_file`), a folder is filled under a temporary name and renamed
(`write_folder`), and an output folder the user names is first claimed (`claim_folder`): created where
missing, refused where it holds files that this tool did not write, checked writable before any work starts.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path

MARKER = "config.json"  # what a tool writes into every output folder it owns, with its name under "tool"


class OutputError(Exception):
    """An output path that cannot be used; str() is one line naming it."""


def replace_file(path: str | os.PathLike[str], write: Callable[[Path], None]) -> None:
    """Create or replace file ``path`` with what ``write(tmp)`` writes to a temporary sibling: a reader sees
    the old file or the whole new one, never part of it; on any exception the old file is left as it was."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}{path.suffix}")  # the suffix: writers that go by it
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_text(path: str | os.PathLike[str], text: str) -> None:
    """``text`` into file ``path``, atomically (`replace_file`)."""
    replace_file(path, lambda tmp: tmp.write_text(text))


def write_json(path: str | os.PathLike[str], data: object) -> None:
    """``data`` as indented JSON into file ``path``, atomically."""
    write_text(path, json.dumps(data, indent=1, sort_keys=False) + "\n")


def write_folder(final: str | os.PathLike[str], fill: Callable[[Path], None]) -> None:
    """Create folder ``final`` by filling a temporary sibling folder and renaming it.

    On any exception the temporary folder is removed and ``final`` is left as it was. An existing
    ``final`` is replaced only after the new one is complete.
    """
    final = Path(final)
    parent = final.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{final.name}.", suffix=".partial", dir=parent))
    except OSError as err:
        raise OutputError(f"{parent}: cannot write there ({err.strerror or err})") from None
    try:
        fill(tmp)
        if final.exists():
            old = parent / f".{final.name}.old{os.getpid()}"
            final.rename(old)
            tmp.rename(final)
            shutil.rmtree(old, ignore_errors=True)
        else:
            tmp.rename(final)
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)


def owner(folder: Path) -> str | None:
    """The tool named in ``folder``'s config.json, None where it has none (or an unreadable one)."""
    try:
        data = json.loads((folder / MARKER).read_text())
    except (OSError, ValueError):
        return None
    return data.get("tool") if isinstance(data, dict) and isinstance(data.get("tool"), str) else None


def check_folder(folder: str | os.PathLike[str], tool: str) -> Path:
    """`claim_folder`'s refusals, without creating or writing anything: for a tool that checks its output
    folder first and claims it only once its other inputs are found good (so a bad input leaves nothing)."""
    folder = Path(folder)
    for above in (folder, *folder.parents):
        if above.exists():
            if not above.is_dir():
                raise OutputError(f"{folder}: {'a file' if above == folder else f'{above} is a file'}, not a folder")
            if not os.access(above, os.W_OK | os.X_OK):
                raise OutputError(f"{folder}: cannot write there ({above} is not writable)")
            break
    if folder.is_dir() and any(folder.iterdir()) and owner(folder) != tool:
        found = owner(folder)
        whose = f"another tool's output ({found})" if found else f"files that {tool} did not write"
        raise OutputError(f"{folder}: holds {whose}; name a new or empty folder")
    return folder


def claim_folder(folder: str | os.PathLike[str], tool: str) -> Path:
    """``folder`` as the output folder of ``tool`` (e.g. "scorp evaluate"): created where missing; an existing
    one must be empty or hold a config.json that ``tool`` wrote (its earlier run, to resume or redo), else
    `OutputError`: a user's files are never overwritten nor removed. Checked writable here, before any work.
    The tool writes its config.json (with ``"tool": tool``) once it has claimed the folder."""
    folder = check_folder(folder, tool)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".write-test."):
            pass
    except OSError as err:
        raise OutputError(f"{folder}: cannot write there ({err.strerror or err})") from None
    return folder

