"""Exact copies of a running simulation: run work in children forked from this process.

SUMO's saveState/loadState does not restore everything (random number streams, route loading,
actuated-light detectors, vehicles off the network), so a scenario with random flows, route
distributions or driver imperfection continues differently after a load. A child forked from the
process holding the libsumo simulation holds the exact same simulation, bit for bit; whatever it
does is gone when it exits, and the parent goes on as if nothing happened.

The work a child runs must stay inside libsumo, numpy and plain Python: torch's thread pool does
not survive a fork. Children write to /dev/null (SUMO's output files and logs are shared with the
parent) and hand their result back through a pipe.
"""

from __future__ import annotations

import contextlib
import gc
import os
import pickle
import selectors
import signal
import traceback
import warnings
from collections.abc import Callable
from typing import Any


class ForkError(RuntimeError):
    """A forked child failed; str() is one line: which item and why."""

    def __init__(self, message: str, error_type: str = "", details: str = "") -> None:
        super().__init__(message)
        self.error_type, self.details = error_type, details


def available_cpus() -> int:
    """CPUs this process may run on."""
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1


def _child(fn: Callable[[int], Any], item: int, write_fd: int) -> None:
    """Runs in the child: compute, send (ok, payload), exit without running any parent cleanup."""
    try:
        gc.disable()  # a collection would touch (and so copy) every page of the parent's heap
        devnull = os.open(os.devnull, os.O_RDWR)
        for fd in map(int, os.listdir("/proc/self/fd") if os.path.isdir("/proc/self/fd") else range(3)):
            if fd not in (write_fd, devnull):
                with contextlib.suppress(OSError):
                    os.dup2(devnull, fd)
        try:
            payload = pickle.dumps((True, fn(item)), protocol=pickle.HIGHEST_PROTOCOL)
        except BaseException as err:  # reported to the parent, which raises
            payload = pickle.dumps((False, (type(err).__name__, str(err), traceback.format_exc())))
        view = memoryview(payload)
        while view:
            view = view[os.write(write_fd, view):]
    finally:
        os._exit(0)


def fork_map(fn: Callable[[int], Any], count: int, workers: int = 1) -> list[Any]:
    """``[fn(0), ..., fn(count - 1)]``, each computed in its own child forked from this process's current
    state, at most ``workers`` children at a time; results in item order.

    A child that raises makes this raise `ForkError` with the child's exception type and message; a child
    that dies (a crash inside SUMO, say) makes it raise `ForkError` naming the signal.
    """
    if not hasattr(os, "fork"):
        raise ForkError("exact branching forks the simulation process; this platform has no os.fork")
    workers = max(1, min(workers, count))
    results: list[Any] = [None] * count
    buffers: dict[int, bytearray] = {}
    live: dict[int, tuple[int, int]] = {}  # read fd → (item, pid)
    to_reap: list[int] = []
    failure: ForkError | None = None
    next_item = 0
    with selectors.DefaultSelector() as selector, warnings.catch_warnings():
        # Python >= 3.12 warns about forking a multi-threaded process; the child only runs libsumo and numpy.
        warnings.simplefilter("ignore", DeprecationWarning)
        try:
            while next_item < count or live:
                while next_item < count and len(live) < workers and failure is None:
                    read_fd, write_fd = os.pipe()
                    pid = os.fork()
                    if pid == 0:
                        os.close(read_fd)
                        _child(fn, next_item, write_fd)
                    os.close(write_fd)
                    live[read_fd], buffers[read_fd] = (next_item, pid), bytearray()
                    selector.register(read_fd, selectors.EVENT_READ)
                    next_item += 1
                if not live:
                    break
                for key, _ in selector.select():
                    fd = key.fd
                    chunk = os.read(fd, 1 << 20)
                    if chunk:
                        buffers[fd] += chunk
                        continue
                    selector.unregister(fd)
                    os.close(fd)
                    item, pid = live.pop(fd)
                    to_reap.append(pid)
                    error = _outcome(item, pid, bytes(buffers.pop(fd)), results)
                    if error is not None and failure is None:
                        failure = error
        finally:
            for fd, (_, pid) in live.items():  # only when interrupted: stop and reap the rest
                with contextlib.suppress(OSError):
                    os.kill(pid, signal.SIGKILL)
                os.close(fd)
                to_reap.append(pid)
            for pid in to_reap:
                with contextlib.suppress(ChildProcessError):
                    os.waitpid(pid, 0)
    if failure is not None:
        raise failure
    return results


def _outcome(item: int, pid: int, data: bytes, results: list[Any]) -> ForkError | None:
    """Store the child's result, or the error it reported or died with."""
    try:
        ok, payload = pickle.loads(data)
    except Exception:
        _, status = os.waitpid(pid, 0)
        how = (f"was killed by {signal.Signals(os.WTERMSIG(status)).name}" if os.WIFSIGNALED(status)
               else f"exited with code {os.WEXITSTATUS(status)}")
        return ForkError(f"item {item}: the forked simulation {how} before sending its result", "died")
    if ok:
        results[item] = payload
        return None
    error_type, message, details = payload
    return ForkError(f"item {item}: {error_type}: {message}", error_type, details)
