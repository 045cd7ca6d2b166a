"""Decode throughput of the WOMD reader: MB/s and scenarios/s, split into framing, parsing, typing.

    python scripts/bench_decode.py [FILE.tfrecord] [--repeat 30]

Defaults to the real record in ../shared/womd/. The file is copied N times into one temporary
shard so that the streaming reader, not a warm single record, is measured. Single process.
Typed conversion (parsed proto and its record's bytes → typed Scenario) is also given as a multiple
of the protobuf parse of the same records, both timed in this run (target: at most 3x): with the C wire walks
of converters/womd/_wire.c where they are built, and with the numpy bulk readers alone (what a machine
without a C compiler at install time runs), side by side.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from converters.womd import native_readers
from converters.womd.decode import _from_proto, iter_scenarios
from converters.womd.proto import scenario_pb2 as pb
from converters.womd.tfrecord import TFRecordFile, write_tfrecord

DEFAULT = Path(__file__).resolve().parents[1].parent / "shared" / "womd" / "motion_data_one_scenario.tfrecord"


def _best(fn, rounds: int = 3) -> float:
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file", nargs="?", type=Path, default=DEFAULT)
    parser.add_argument("--repeat", type=int, default=30, help="copies of the file's records in the shard")
    args = parser.parse_args()
    records = list(TFRecordFile(args.file))
    with tempfile.TemporaryDirectory() as tmp:
        shard = Path(tmp) / "shard.tfrecord"
        write_tfrecord(shard, records * args.repeat)
        n = len(records) * args.repeat
        mb = shard.stat().st_size / 1e6
        framing = _best(lambda: sum(1 for _ in TFRecordFile(shard)))
        parse = _best(lambda: [pb.Scenario.FromString(r) for r in TFRecordFile(shard)])
        parse_only = _best(lambda: [pb.Scenario.FromString(r) for r in records * args.repeat])
        parsed = [(pb.Scenario.FromString(r), r) for r in records]
        typing = _best(lambda: [_from_proto(p, r, "bench", 0) for p, r in parsed * args.repeat])
        total = _best(lambda: sum(1 for _ in iter_scenarios(shard)))
        built = native_readers.AVAILABLE
        native_readers.AVAILABLE = False
        try:
            numpy_typing = _best(lambda: [_from_proto(p, r, "bench", 0) for p, r in parsed * args.repeat])
        finally:
            native_readers.AVAILABLE = built
    print(f"file: {args.file} ({n} scenarios, {mb:.1f} MB in the shard)")
    print(f"framing + both CRCs : {mb / framing:8.1f} MB/s")
    print(f"  + protobuf parse   : {mb / parse:8.1f} MB/s")
    print(f"protobuf parse only : {parse_only / n * 1e3:8.2f} ms/scenario")
    readers = "C wire walks" if built else "numpy bulk readers: converters.womd._wire is not built"
    print(f"typed conversion    : {typing / n * 1e3:8.2f} ms/scenario "
          f"({typing / parse_only:.1f}x the protobuf parse of the same records; target <= 3x) [{readers}]")
    print(f"  numpy readers only: {numpy_typing / n * 1e3:8.2f} ms/scenario ({numpy_typing / parse_only:.1f}x)")
    print(f"end to end          : {mb / total:8.1f} MB/s, {n / total:6.1f} scenarios/s "
          f"({total / n * 1e3:.1f} ms/scenario; target >= 20 scenarios/s on one core)")


if __name__ == "__main__":
    main()
