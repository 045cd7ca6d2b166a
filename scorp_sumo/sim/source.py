"""Where an episode comes from: a converted scenario bundle, or a user's own .sumocfg.

A user's .sumocfg is read as plain SUMO would read it, except for the options only sumo-gui knows
(``gui-settings-file``, ``osg-view``, ...): plain ``sumo`` refuses to start on some of them, so they
are left out, with a note in `ScenarioSource.notes`. SUMO's own option template (``sumo
--save-template``) says which options are GUI-only and which hold file names.
"""

from __future__ import annotations

import functools
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import sumo

from scorp_sumo.bundle import Bundle, load_bundle

# Options of GUI builds that plain sumo's template does not list at all.
_GUI_BUILD_ONLY = frozenset({"osg-view"})


@functools.cache
def sumo_options() -> dict[str, tuple[str, str, str]]:
    """Every option plain sumo knows, synonyms included → (name, section, type), from ``sumo --save-template``."""
    with tempfile.TemporaryDirectory(prefix="scorp-sumo-template-") as tmp:
        template = Path(tmp) / "template.xml"
        subprocess.run([str(Path(sumo.SUMO_HOME) / "bin" / "sumo"), "--save-template", str(template)],
                       check=True, capture_output=True, timeout=60)
        root = ET.parse(template).getroot()
    options = {}
    for section in root:
        for option in section:
            for name in (option.tag, *(option.get("synonymes") or "").split()):
                options[name] = (option.tag, section.tag, option.get("type", ""))
    return options


def _config_options(path: Path) -> list[tuple[str, str]]:
    """(name, value) of every option in a .sumocfg, in file order."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as err:
        raise ValueError(f"{path}: not a readable .sumocfg ({err})") from None
    return [(option.tag, option.get("value", option.get("v", ""))) for section in root for option in section
            if option.tag is not ET.Comment]


class ScenarioSource:
    """A scenario for `CoSim`: a converted bundle (logs, roles, signals) or a plain .sumocfg.

    ``options``: None where SUMO reads the file itself (``-c FILE``); where GUI-only options had to go,
    the remaining (name, value) options, file names made absolute (SUMO resolves them from the file's folder).
    """

    def __init__(self, sumocfg: Path, net: Path, bundle: Bundle | None = None,
                 options: tuple[tuple[str, str], ...] | None = None, notes: tuple[str, ...] = ()) -> None:
        self.sumocfg, self.net, self.bundle = Path(sumocfg), Path(net), bundle
        self.options, self.notes = options, notes
        self.name = bundle.scenario_id if bundle else self.sumocfg.stem
        # What `open` takes to make the same source again (in a worker process, say).
        self.path = bundle.path if bundle else self.sumocfg

    @classmethod
    def from_bundle(cls, path: str | Path | Bundle) -> ScenarioSource:
        bundle = path if isinstance(path, Bundle) else load_bundle(path)
        return cls(bundle.sumocfg, bundle.net, bundle)

    @classmethod
    def from_sumocfg(cls, path: str | Path) -> ScenarioSource:
        """A user's own SUMO scenario; the net is read from the .sumocfg."""
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such .sumocfg")
        options = _config_options(path)
        known = sumo_options()
        nets = [value for name, value in options if known.get(name, (name,))[0] == "net-file"]
        if not nets:
            raise ValueError(f"{path}: the .sumocfg names no net-file")
        if not (path.parent / nets[0]).is_file():  # else the net reader's own error: 'unknown url type'
            raise FileNotFoundError(f"{path}: its net-file {nets[0]} does not exist ({path.parent / nets[0]})")
        gui = [name for name, _ in options if name in _GUI_BUILD_ONLY or known.get(name, ("", ""))[1] == "gui_only"]
        if not gui:
            return cls(path, path.parent / nets[0])
        kept = []
        for name, value in options:
            if name in gui:
                continue
            name, _, kind = known.get(name, (name, "", ""))
            if kind == "FILE" and value:
                value = ",".join(str(path.parent / item.strip()) for item in value.split(","))
            kept.append((name, value))
        note = f"{path}: left out GUI-only option{'s' * (len(gui) > 1)} {', '.join(gui)} (plain sumo runs it)"
        return cls(path, path.parent / nets[0], options=tuple(kept), notes=(note,))

    def sumo_command(self, overrides: dict[str, str]) -> list[str]:
        """The ``sumo`` command line that runs this scenario with ``overrides`` (option name → value) on top."""
        given = ["-c", str(self.sumocfg)] if self.options is None else [
            arg for name, value in self.options if name not in overrides for arg in (f"--{name}", value)]
        return ["sumo", *given, *(arg for name, value in overrides.items() for arg in (f"--{name}", value))]

    @classmethod
    def open(cls, path: str | Path) -> ScenarioSource:
        """A bundle folder or a .sumocfg file."""
        path = Path(path)
        return cls.from_sumocfg(path) if path.suffix == ".sumocfg" else cls.from_bundle(path)
