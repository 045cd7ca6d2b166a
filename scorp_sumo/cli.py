"""The `scorp` command line. Each subcommand is a small function over a config dataclass."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from converters.errors import ConversionError, RecordError


def _cmd_inspect(args: argparse.Namespace) -> int:
    from converters.womd.decode import scan_scenarios, scenario_files
    from converters.womd.summary import summarize

    read = failed = 0
    for path in scenario_files(args.files):
        if not path.is_file():
            raise ConversionError(f"{path}: no such file")
        for index, item in scan_scenarios(path):
            if isinstance(item, RecordError):
                failed += 1
                if not (args.skip_invalid and item.recoverable):
                    raise item
                print(f"skipped {item}", file=sys.stderr)
                continue
            read += 1
            print(f"{path} record {index}: {summarize(item, max_issues=-1 if args.all_issues else 5)}")
    if failed:
        print(f"{read} scenarios read, {failed} bad records skipped", file=sys.stderr)
    return 0 if read else 1


def _add_inspect(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("inspect", help="summarise the scenarios of WOMD TFRecord files",
                       description="Print a readable summary per scenario: tracks by type, map features "
                                   "by kind, signals, time span, and decoding issues.")
    p.add_argument("files", nargs="+", type=Path, help="TFRecord files (or folders of them)")
    p.add_argument("--skip-invalid", action="store_true", help="go on past bad records and report them")
    p.add_argument("--all-issues", action="store_true", help="list every decoding issue, not the first five")
    p.set_defaults(func=_cmd_inspect)


SUBCOMMANDS: tuple[Callable[[argparse._SubParsersAction], None], ...] = (_add_inspect,)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="scorp", description="SCORP planning with SUMO co-simulation.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for add in SUBCOMMANDS:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ConversionError, OSError) as err:
        print(f"scorp {args.command}: error: {err}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"scorp {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
