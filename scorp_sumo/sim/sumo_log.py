"""SUMO's messages into the episode log, and libsumo's errors as one-line `SimulationError`s.

libsumo writes its warnings and errors (collisions, emergency braking, why a start failed) straight to
the process's file descriptor 2, past Python's sys.stderr (and its few messages to descriptor 1). While
SUMO runs, `SumoLog.capture` points them at the episode's log file, so the terminal stays clean,
nothing is lost, and the real reason of a failed start can be read back.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path


class SimulationError(RuntimeError):
    """SUMO failed; the message is one line naming the scenario, the step and SUMO's own words."""


class SumoLog:
    """The log file of the current episode (truncated by `restart`)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._fd = -1

    def restart(self) -> None:
        self.close()
        self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_APPEND, 0o644)

    def size(self) -> int:
        return os.lseek(self._fd, 0, os.SEEK_END) if self._fd >= 0 else 0

    @contextlib.contextmanager
    def capture(self, fds: tuple[int, ...] = (2,)) -> Iterator[None]:
        """The descriptors ``fds`` write to the log inside the block (stderr alone by default: this runs every step)."""
        if self._fd < 0:
            yield
            return
        saved = [os.dup(fd) for fd in fds]
        try:
            for fd in fds:
                os.dup2(self._fd, fd)
            yield
        finally:
            for fd, copy in zip(fds, saved, strict=True):
                os.dup2(copy, fd)
                os.close(copy)

    def errors_since(self, offset: int) -> list[str]:
        """SUMO's 'Error: ...' lines written after byte ``offset``, without the prefix."""
        try:
            with open(self.path, "rb") as f:
                f.seek(offset)
                text = f.read().decode("utf-8", "replace")
        except OSError:
            return []
        return [line.removeprefix("Error: ").strip() for line in text.splitlines() if line.startswith("Error:")]

    def detach(self) -> None:
        """Stop capturing without closing the file (in a forked child, whose descriptors point elsewhere)."""
        self._fd = -1

    def close(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1
