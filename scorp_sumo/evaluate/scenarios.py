"""What `scorp evaluate --scenarios` accepts, resolved to a list of scenarios (bundle folders, .sumocfg files).

- a bundle folder (it holds ``bundle.json``) or a ``.sumocfg`` file: itself;
- a folder of bundles and/or .sumocfg files: every bundle below it and every .sumocfg not inside one (sorted);
- a list file (any other file, for example what `scorp split` writes): one scenario per line, relative to the
  list file's folder, blank lines and ``#`` comments skipped; each line is resolved as above.
"""

from __future__ import annotations

from pathlib import Path

from converters.bundle_format import MANIFEST


def _is_bundle(path: Path) -> bool:
    return (path / MANIFEST).is_file()


def _inside_bundle(path: Path, root: Path) -> bool:
    """Whether a file below ``root`` (not itself a bundle) belongs to a bundle: a bundle's own .sumocfg."""
    return any(_is_bundle(parent) for parent in path.parents if root in parent.parents)


def _expand(path: Path, seen_lists: tuple[Path, ...]) -> list[Path]:
    if path.is_dir():
        if _is_bundle(path):
            return [path]
        found = [p.parent for p in path.rglob(MANIFEST)]
        found += [p for p in path.rglob("*.sumocfg") if not _inside_bundle(p, path)]
        if not found:
            raise FileNotFoundError(f"{path}: no scenario bundle or .sumocfg in this folder")
        return sorted(found)
    if path.suffix == ".sumocfg":
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such .sumocfg")
        return [path]
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such scenario, folder or list file")
    if path.resolve() in seen_lists:
        raise ValueError(f"{path}: the list file names itself (directly or through another list)")
    out = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        entry = line.split("#", 1)[0].strip()
        if entry:
            try:
                out += _expand(path.parent / entry, (*seen_lists, path.resolve()))
            except (FileNotFoundError, ValueError) as err:
                raise type(err)(f"{path} line {number}: {err}") from None
    return out


def resolve_scenarios(paths: list[str | Path] | tuple[str | Path, ...]) -> list[Path]:
    """Every scenario the ``paths`` name, each once, in the order given (see the module docstring)."""
    out: dict[Path, None] = {}
    for path in paths:
        for scenario in _expand(Path(path), ()):
            out.setdefault(scenario, None)
    return list(out)
