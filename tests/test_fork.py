"""Forked copies of the process: results in order, the parent untouched, failures and crashes reported."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from scorp_sumo.sim.fork import ForkError, fork_map, reap, trim_heap


@pytest.mark.parametrize("workers", [1, 2, 3])
def test_results_come_back_in_order_and_the_parent_is_untouched(workers: int) -> None:
    state = {"calls": 0, "pids": set()}

    def work(i: int) -> tuple[int, int, int]:
        state["calls"] += 1  # each child changes its own copy
        return i * i, os.getpid(), state["calls"]

    out = fork_map(work, 7, workers)
    assert [square for square, _, _ in out] == [i * i for i in range(7)]
    assert os.getpid() not in {pid for _, pid, _ in out} and state["calls"] == 0
    # One worker: every item in a fresh copy. Several: a chunk's child runs its last item itself.
    calls = [c for _, _, c in out]
    assert calls == [1] * 7 if workers == 1 else max(calls) == 1
    big = fork_map(lambda i: bytes(3_000_000) + bytes([i]), 3, workers)  # larger than a pipe's buffer
    assert [b[-1] for b in big] == [0, 1, 2] and all(len(b) == 3_000_001 for b in big)


@pytest.mark.parametrize("workers", [1, 2])
def test_a_failing_child_names_its_item_and_error(workers: int) -> None:
    def work(i: int) -> int:
        if i == 4:
            raise ValueError("bad candidate")
        return i

    with pytest.raises(ForkError) as caught:
        fork_map(work, 6, workers)
    error = caught.value
    assert error.item == 4 and error.error_type == "ValueError" and error.message == "bad candidate"
    assert str(error) == "item 4: ValueError: bad candidate" and "Traceback" in error.details


@pytest.mark.parametrize("workers", [1, 2])
def test_a_crashing_child_is_reported_with_its_signal(workers: int) -> None:
    def work(i: int) -> int:
        if i == 2:
            os.kill(os.getpid(), signal.SIGSEGV)
        return i

    with pytest.raises(ForkError, match="killed by SIGSEGV") as caught:
        fork_map(work, 4, workers)
    assert caught.value.item == 2
    assert fork_map(lambda i: i, 3, workers) == [0, 1, 2]  # nothing left behind
    reap(block=True)
    assert not zombies()


def zombies() -> list[int]:
    """This process's children that exited and were not reaped."""
    children = [int(c) for task in Path("/proc/self/task").iterdir() for c in (task / "children").read_text().split()]
    return [c for c in children if Path(f"/proc/{c}/stat").read_text().rsplit(")", 1)[1].split()[0] == "Z"]


def test_a_process_that_only_simulates_does_not_load_torch() -> None:
    """torch roughly doubles what forking the simulation costs; the co-simulation side must not import it."""
    code = ("import sys; import scorp_sumo.sim.cosim, scorp_sumo.sim.workers, scorp_sumo.roadmap; "
            "print('torch' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_trim_heap_returns_freed_memory_so_forks_stay_cheap() -> None:
    # Many mid-sized tensors freed after a backward stay mapped by glibc's allocator (the heap a later fork
    # must copy page tables for); trim_heap hands them back.
    torch = pytest.importorskip("torch")

    def resident_mb() -> float:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20

    start = resident_mb()
    tensors = [torch.randn(500, 500, requires_grad=True) for _ in range(400)]  # ~400 MB with their grads
    sum((t * 2).sum() for t in tensors).backward()
    del tensors
    trim_heap()
    assert resident_mb() - start < 150
