"""The `scorp` command line. Each subcommand is a small function over a config dataclass."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from converters.errors import ConversionError, RecordError
from converters.files import OutputError, claim_folder
from scorp_sumo.config import add_config_arguments, config_from_args


def _tfrecord_files(paths: list[Path]) -> list[Path]:
    """The TFRecord files ``paths`` name: files as given, folders by the TFRecord files in them; a path that is
    neither, or a folder without one, is a one-line error naming it."""
    from converters.womd.decode import scenario_files

    files = []
    for path in paths:
        if not path.exists():
            raise ConversionError(f"{path}: no such file or folder")
        found = scenario_files([path])
        if not found:
            raise ConversionError(f"{path}: no TFRecord files found (a folder's files need .tfrecord in their name)")
        files += found
    return files


def _cmd_inspect(args: argparse.Namespace) -> int:
    from converters.womd.decode import scan_scenarios
    from converters.womd.summary import summarize

    read = failed = 0
    for path in _tfrecord_files(args.files):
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


def _add_inspect(sub: argparse._SubParsersAction, text: str) -> None:
    p = sub.add_parser("inspect", help=text,
                       description="Print a readable summary per scenario: tracks by type, map features "
                                   "by kind, signals, time span, and decoding issues.")
    p.add_argument("files", nargs="+", type=Path, help="TFRecord files (or folders of them)")
    p.add_argument("--skip-invalid", action="store_true", help="go on past bad records and report them")
    p.add_argument("--all-issues", action="store_true", help="list every decoding issue, not the first five")
    p.set_defaults(func=_cmd_inspect)


def _cmd_convert(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from converters.agents import AgentConfig
    from converters.convert import Configs, ConvertConfig, convert_all, jobs, summary_line
    from converters.routes import RouteConfig
    from converters.sumo_net import NetworkConfig

    configs = Configs(
        convert=config_from_args(ConvertConfig, args), network=config_from_args(NetworkConfig, args, "net_"),
        agents=config_from_args(AgentConfig, args, "agents_"), routes=config_from_args(RouteConfig, args, "routes_"),
    )
    paths = _tfrecord_files(args.inputs)
    if not args.out.is_dir():  # bundles go beside what a folder holds; a file where the folder must be: one line
        claim_folder(args.out, "scorp convert")
    total = sum(1 for _ in jobs(paths))
    outcomes = []
    with tqdm(total=total, unit="scenario", desc="convert", disable=None, file=sys.stderr) as bar:
        for outcome in convert_all(paths, args.out, configs, args.workers, args.force, use_ray=args.ray,
                                   ray_address=args.ray_address):
            outcomes.append(outcome)
            bar.update(1)
            if outcome.status == "failed" or (outcome.status == "invalid" and not args.skip_invalid):
                tqdm.write(f"failed: {outcome.message}", file=sys.stderr)
            elif outcome.status == "invalid":
                tqdm.write(f"skipped invalid record: {outcome.message}", file=sys.stderr)
            elif outcome.status == "converted" and args.verbose:
                tqdm.write(f"converted {outcome.scenario_id} -> {args.out / outcome.folder}", file=sys.stderr)
    print(f"{summary_line(outcomes)} -> {args.out}")
    bad = [o for o in outcomes if o.status == "failed" or (o.status == "invalid" and not args.skip_invalid)]
    return 1 if bad else 0


def _add_convert(sub: argparse._SubParsersAction, text: str) -> None:
    from converters.agents import AgentConfig
    from converters.convert import ConvertConfig
    from converters.routes import RouteConfig
    from converters.sumo_net import NetworkConfig

    p = sub.add_parser("convert", help=text,
                       description="Convert every scenario of the given WOMD TFRecord files into a scenario "
                                   "bundle (SUMO net, routes, sumocfg, logged tracks, map, signals, report) "
                                   "under --out. Complete bundles are skipped unless --force; a failing "
                                   "scenario is reported and the others go on; the exit code is 1 if any failed. "
                                   "--ray spreads the scenarios over a Ray cluster (the filesystem of --out "
                                   "shared by its machines).")
    p.add_argument("inputs", nargs="+", type=Path, help="TFRecord files (or folders of them)")
    p.add_argument("--out", type=Path, required=True, help="folder that receives one bundle folder per scenario")
    p.add_argument("--workers", type=int, default=None,
                   help="worker processes (default: 1); with --ray, the most scenarios in flight at once "
                        "(default: twice the cluster's CPUs)")
    p.add_argument("--ray", action="store_true",
                   help="one Ray task per scenario (pip install 'scorp-sumo[ray]'), on a local Ray or the "
                        "cluster of --ray-address; each task writes its bundle straight into --out, so on several "
                        "machines --out and the inputs must be on a filesystem they all share")
    p.add_argument("--ray-address", metavar="ADDR", default=None,
                   help="address of a running Ray cluster (e.g. auto, or HEAD:6379); implies --ray "
                        "(default: RAY_ADDRESS if set, else a local Ray)")
    p.add_argument("--force", action="store_true", help="rebuild bundles that are already complete")
    p.add_argument("--skip-invalid", action="store_true",
                   help="skip bad records (reported) instead of counting them as failures")
    p.add_argument("-v", "--verbose", action="store_true", help="print a line per converted scenario")
    add_config_arguments(p, ConvertConfig)
    add_config_arguments(p, NetworkConfig, "net_")
    add_config_arguments(p, AgentConfig, "agents_")
    add_config_arguments(p, RouteConfig, "routes_")
    p.set_defaults(func=_cmd_convert)


def _add_pretrain(sub: argparse._SubParsersAction, text: str) -> None:
    from scorp_sumo.train.pretrain import add_pretrain_parser

    add_pretrain_parser(sub, text)


def _add_train(sub: argparse._SubParsersAction, text: str) -> None:
    from scorp_sumo.posttrain.methods import add_train_parser

    add_train_parser(sub, text)


def _add_collect(sub: argparse._SubParsersAction, text: str) -> None:
    from scorp_sumo.posttrain.methods import add_collect_parser

    add_collect_parser(sub, text)


def _add_generate(sub: argparse._SubParsersAction, text: str) -> None:
    from scorp_sumo.train.generate import add_generate_parser

    add_generate_parser(sub, text)


def _add_evaluate(sub: argparse._SubParsersAction, text: str) -> None:
    from scorp_sumo.evaluate.run import add_evaluate_parser

    add_evaluate_parser(sub, text)


def _add_split(sub: argparse._SubParsersAction, text: str) -> None:
    from scorp_sumo.evaluate.split import add_split_parser

    add_split_parser(sub, text)


def _add_render(sub: argparse._SubParsersAction, text: str) -> None:
    from scorp_sumo.render.run import add_render_parser

    add_render_parser(sub, text)


def _add_plot(sub: argparse._SubParsersAction, text: str) -> None:
    from scorp_sumo.render.curves import add_plot_parser

    add_plot_parser(sub, text)


def _add_demo(sub: argparse._SubParsersAction, text: str) -> None:
    from scorp_sumo.demo import add_demo_parser

    add_demo_parser(sub, text)


# name → (one line for `scorp --help`, what builds its parser; the heavy imports happen in there).
SUBCOMMANDS: dict[str, tuple[str, Callable[[argparse._SubParsersAction, str], None]]] = {
    "demo": ("the whole job on the bundled data: convert, post-train, evaluate, draw (minutes on a CPU)", _add_demo),
    "inspect": ("summarise the scenarios of WOMD TFRecord files", _add_inspect),
    "convert": ("convert WOMD scenarios into SUMO scenario bundles", _add_convert),
    "pretrain": ("imitation pre-training of the diffusion planner", _add_pretrain),
    "generate": ("record demonstrations from plain SUMO scenarios as scenario bundles", _add_generate),
    "train": ("post-train a planner: VG-GRPO in the SUMO closed loop, SFT, DPO or offline RL", _add_train),
    "collect": ("collect a rollout dataset of a planner in the closed loop (for DPO and offline RL)", _add_collect),
    "evaluate": ("closed-loop tables of planners and baselines on scenario sets", _add_evaluate),
    "split": ("low / high / full scenario lists from a planner's closed-loop scores", _add_split),
    "render": ("draw closed-loop episodes of planners side by side (.png, .gif, .mp4)", _add_render),
    "plot": ("draw a training run's curves (reward, KL, grad norm, gate fractions) to a PNG", _add_plot),
}


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """Every subcommand's parser, or only ``command``'s with the others listed by name and help: so that
    `scorp convert` never imports what `scorp pretrain` needs (torch)."""
    parser = argparse.ArgumentParser(prog="scorp", description="SCORP planning with SUMO co-simulation.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (text, add) in SUBCOMMANDS.items():
        if command is None or name == command:
            add(sub, text)
        else:
            sub.add_parser(name, help=text)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    command = next((a for a in argv if not a.startswith("-")), "")
    args = build_parser(command if command in SUBCOMMANDS else "").parse_args(argv)
    try:
        return args.func(args)
    except (ConversionError, OutputError, OSError) as err:
        print(f"scorp {args.command}: error: {err}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"scorp {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
