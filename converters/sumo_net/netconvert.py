"""Running netconvert on plain XML and loading the result in SUMO, with errors and warnings counted."""

from __future__ import annotations

import os
import subprocess
from dataclasses import dataclass
from pathlib import Path

import sumo

from converters.errors import ConversionError

# Keep WOMD coordinates and lane shapes: no offset, no cutting lanes back at nodes, no moving a lane's first
# point sideways where wide lanes meet at a junction (avoid-overlap: up to 2 m off the WOMD centre line), no
# guessed extras.
NETCONVERT_OPTIONS = (
    "--offset.disable-normalization", "true",
    "--junctions.minimal-shape", "true",
    "--geometry.avoid-overlap", "false",
    "--geometry.remove", "false",
    "--no-turnarounds", "true",
    "--tls.guess", "false",
    "--tls.default-type", "static",
    "--junctions.join", "false",
    "--edges.join", "false",
    "--no-warnings", "false",
)


@dataclass(frozen=True)
class ToolRun:
    """Outcome of one SUMO tool run: warning lines and error lines from its logs, wall seconds."""

    warnings: tuple[str, ...]
    errors: tuple[str, ...]
    seconds: float


def sumo_binary(name: str) -> str:
    return os.path.join(sumo.SUMO_HOME, "bin", name)


def _log_lines(path: Path, prefix: str) -> tuple[str, ...]:
    if not path.is_file():
        return ()
    return tuple(line.strip() for line in path.read_text(errors="replace").splitlines() if line.startswith(prefix))


def run_netconvert(plain: dict[str, Path], net_path: Path, scenario_id: str, extra: tuple[str, ...] = (),
                   timeout_s: float = 300.0) -> ToolRun:
    """netconvert plain XML → net_path; raises ConversionError with netconvert's first error line."""
    import time

    log = net_path.with_suffix(".netconvert.log")
    cmd = [sumo_binary("netconvert"), "--node-files", str(plain["nodes"]), "--edge-files", str(plain["edges"]),
           "--connection-files", str(plain["connections"]), "--output-file", str(net_path),
           "--message-log", str(log), "--error-log", str(log), *NETCONVERT_OPTIONS, *extra]
    start = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s, check=False)
    except subprocess.TimeoutExpired:
        raise ConversionError(f"scenario {scenario_id}: netconvert ran past {timeout_s:.0f} s") from None
    seconds = time.perf_counter() - start
    errors = _log_lines(log, "Error") or tuple(
        line.strip() for line in proc.stderr.splitlines() if line.startswith("Error"))
    if proc.returncode != 0 or errors or not net_path.is_file():
        first = errors[0] if errors else (proc.stderr.strip().splitlines() or [f"exit status {proc.returncode}"])[0]
        raise ConversionError(f"scenario {scenario_id}: netconvert failed: {first}")
    return ToolRun(_log_lines(log, "Warning"), (), seconds)


def load_in_sumo(net_path: Path, scenario_id: str, timeout_s: float = 120.0) -> ToolRun:
    """Load the net in the sumo binary for one step; its errors and warnings come from its log file."""
    import time

    log = net_path.with_suffix(".sumo.log")
    cmd = [sumo_binary("sumo"), "-n", str(net_path), "--begin", "0", "--end", "1", "--no-step-log", "true",
           "--message-log", str(log), "--error-log", str(log)]
    start = time.perf_counter()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s, check=False)
    except subprocess.TimeoutExpired:
        raise ConversionError(f"scenario {scenario_id}: sumo did not load the network within {timeout_s:.0f} s") \
            from None
    errors = _log_lines(log, "Error")
    if proc.returncode != 0 and not errors:
        errors = (f"sumo exited with status {proc.returncode}",)
    return ToolRun(_log_lines(log, "Warning"), errors, time.perf_counter() - start)
