"""Errors of the conversion pipeline. Each one renders as a single line that names the input."""

from __future__ import annotations


class ConversionError(Exception):
    """A problem with an input file or scenario; str() is one line naming the file."""


class RecordError(ConversionError):
    """A bad record in a TFRecord file: names the file, the record index and the problem."""

    def __init__(self, path: str, index: int | None, problem: str, *, recoverable: bool = True) -> None:
        self.path = str(path)
        self.index = index
        self.problem = problem
        # False when the framing itself is broken, so no later record can be located.
        self.recoverable = recoverable
        where = f"{self.path}: record {index}" if index is not None else self.path
        super().__init__(f"{where}: {problem}")
