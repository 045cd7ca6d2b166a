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

import atexit
import contextlib
import ctypes
import gc
import os
import pickle
import selectors
import signal
import traceback
import warnings
from collections.abc import Callable
from typing import Any


def trim_heap() -> None:
    """Give the memory the C allocator holds free back to the OS (glibc's malloc_trim; elsewhere nothing). A
    fork copies the page tables of the whole resident set: after an update with large mini-batches has left
    gigabytes free but mapped, every branch fork pays for them (measured: branching 2.5x slower)."""
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL("libc.so.6").malloc_trim(0)


class ForkError(RuntimeError):
    """A forked child failed; str() is one line: which item and why."""

    def __init__(self, item: int, error_type: str, message: str, details: str = "") -> None:
        super().__init__(f"item {item}: {error_type}: {message}")
        self.item, self.error_type, self.message, self.details = item, error_type, message, details

    def __reduce__(self):  # a chunk's child passes its grandchild's failure on
        return ForkError, (self.item, self.error_type, self.message, self.details)


# Children that sent their result but may still be tearing down their copy of the address space (milliseconds
# for a big process): waiting for that would put it on the critical path, so they are reaped later.
_EXITING: list[int] = []


def reap(block: bool = False) -> None:
    """Reap the children that have finished exiting (all of them, waiting, with ``block``)."""
    for pid in list(_EXITING):
        with contextlib.suppress(ChildProcessError):
            if os.waitpid(pid, 0 if block else os.WNOHANG) == (0, 0):
                continue
        _EXITING.remove(pid)


atexit.register(reap, True)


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
        except ForkError as err:  # a grandchild's failure, passed on as it is
            payload = pickle.dumps((False, err))
        except BaseException as err:  # reported to the parent, which raises
            payload = pickle.dumps((False, (type(err).__name__, str(err), traceback.format_exc())))
        view = memoryview(payload)
        while view:
            view = view[os.write(write_fd, view):]
        os.close(write_fd)  # the parent has everything: what follows is off its critical path
        reap(block=True)
    finally:
        os._exit(0)


def fork_map(fn: Callable[[int], Any], count: int, workers: int = 1) -> list[Any]:
    """``[fn(0), ..., fn(count - 1)]``, each computed in an exact copy of this process's current state; results
    in item order.

    One worker: a child per item, one at a time. Several: the items are split into ``workers`` chunks, a child
    per chunk at once, each forking a grandchild per item but its last, which it runs itself (so this process
    forks only ``workers`` times and the rest of the work spreads over the cores). A child that raises makes
    this raise `ForkError` with the item, the child's exception type and message; a child that dies (a crash
    inside SUMO, say) makes it raise `ForkError` naming the signal.
    """
    if not hasattr(os, "fork"):
        raise ForkError(0, "OSError", "exact branching forks the simulation process; this platform has no os.fork")
    reap()
    if workers <= 1 or count <= 1:
        return _fork_each(fn, list(range(count)), 1)
    chunks = [c for c in (list(range(count))[k::workers] for k in range(workers)) if c]

    def run_chunk(k: int) -> list[Any]:
        *forked, last = chunks[k]
        results = _fork_each(fn, forked, 1)
        try:
            return [*results, fn(last)]
        except Exception as err:  # name the item, not the chunk
            raise ForkError(last, type(err).__name__, str(err), traceback.format_exc()) from None

    # A chunk's child that dies was running its last item itself (its grandchildren report their own deaths).
    done = _fork_each(run_chunk, list(range(len(chunks))), len(chunks), [c[-1] for c in chunks])
    results: list[Any] = [None] * count
    for chunk, values in zip(chunks, done, strict=True):
        for item, value in zip(chunk, values, strict=True):
            results[item] = value
    return results


def _fork_each(fn: Callable[[int], Any], items: list[int], workers: int, names: list[int] | None = None
               ) -> list[Any]:
    """fn(item) for each item in a child of its own, at most ``workers`` at a time; results in order. ``names``:
    the item numbers errors report (default: the items)."""
    names = items if names is None else names
    results: list[Any] = [None] * len(items)
    buffers: dict[int, bytearray] = {}
    live: dict[int, tuple[int, int]] = {}  # read fd → (position in items, pid)
    failure: ForkError | None = None
    position = 0
    with selectors.DefaultSelector() as selector, warnings.catch_warnings():
        # Python >= 3.12 warns about forking a multi-threaded process; the child only runs libsumo and numpy.
        warnings.simplefilter("ignore", DeprecationWarning)
        try:
            while position < len(items) or live:
                while position < len(items) and len(live) < workers and failure is None:
                    read_fd, write_fd = os.pipe()
                    pid = os.fork()
                    if pid == 0:
                        os.close(read_fd)
                        _child(fn, items[position], write_fd)
                    os.close(write_fd)
                    _EXITING.append(pid)
                    live[read_fd], buffers[read_fd] = (position, pid), bytearray()
                    selector.register(read_fd, selectors.EVENT_READ)
                    position += 1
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
                    where, pid = live.pop(fd)
                    error = _outcome(names[where], pid, bytes(buffers.pop(fd)), results, where)
                    if error is not None and failure is None:
                        failure = error
        finally:
            for fd, (_, pid) in live.items():  # only when interrupted: stop the rest
                with contextlib.suppress(OSError):
                    os.kill(pid, signal.SIGKILL)
                os.close(fd)
            reap(block=bool(live))
    if failure is not None:
        raise failure
    return results


def _outcome(item: int, pid: int, data: bytes, results: list[Any], where: int) -> ForkError | None:
    """Store the child's result, or the error it reported or died with."""
    try:
        ok, payload = pickle.loads(data)
    except Exception:
        _, status = os.waitpid(pid, 0)
        _EXITING.remove(pid)
        how = (f"was killed by {signal.Signals(os.WTERMSIG(status)).name}" if os.WIFSIGNALED(status)
               else f"exited with code {os.WEXITSTATUS(status)}")
        return ForkError(item, "died", f"the forked simulation {how} before sending its result")
    if ok:
        results[where] = payload
        return None
    return payload if isinstance(payload, ForkError) else ForkError(item, *payload)
