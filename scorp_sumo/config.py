"""Frozen dataclass configs as the one source of truth, and their exposure on the command line.

Every field of a config dataclass becomes a ``--field-name`` option whose default and help text
come from the dataclass itself (help from ``field(metadata={"help": ...})``). Validation lives in
each dataclass's ``__post_init__``, so the CLI and the Python API refuse the same values.
"""

from __future__ import annotations

import argparse
import dataclasses
import types
import typing
from typing import Any, TypeVar

T = TypeVar("T")


def _scalar_type(annotation: Any) -> type:
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        return _scalar_type(args[0])
    return annotation


def add_config_arguments(parser: argparse.ArgumentParser, cls: type, prefix: str = "") -> None:
    """Add one option per field of the dataclass ``cls`` (booleans become --x/--no-x)."""
    hints = typing.get_type_hints(cls)
    group = parser.add_argument_group(f"{cls.__name__} options")
    for f in dataclasses.fields(cls):
        if not f.init:
            continue
        kind = _scalar_type(hints[f.name])
        default = f.default if f.default is not dataclasses.MISSING else f.default_factory()  # type: ignore[misc]
        flag = "--" + (prefix + f.name).replace("_", "-")
        text = f.metadata.get("help", "").replace("%", "%%")  # argparse %-formats help texts
        if kind is bool:
            group.add_argument(flag, dest=prefix + f.name, action=argparse.BooleanOptionalAction,
                               default=default, help=text)
        elif typing.get_origin(kind) is tuple:
            # tuple[str, ...]: each occurrence adds one value (--flag=--opt for values that start with '-').
            (item, *_) = typing.get_args(kind)
            group.add_argument(flag, dest=prefix + f.name, type=item, action="append", default=None,
                               help=f"{text} (repeatable; default: {' '.join(map(str, default)) or 'none'})")
        else:
            group.add_argument(flag, dest=prefix + f.name, type=kind, default=default,
                               help=f"{text} (default: {default})".strip())


def config_from_args(cls: type[T], args: argparse.Namespace, prefix: str = "") -> T:
    """Build ``cls`` from the options that `add_config_arguments` added."""
    values = {}
    for f in dataclasses.fields(cls):  # type: ignore[arg-type]
        if not f.init:
            continue
        value = getattr(args, prefix + f.name)
        if isinstance(value, list):
            value = tuple(value)
        elif value is None and f.default is not dataclasses.MISSING:
            value = f.default
        values[f.name] = value
    try:
        return cls(**values)
    except ValueError as err:
        raise SystemExit(f"error: {err}") from None
