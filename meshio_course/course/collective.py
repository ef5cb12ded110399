"""What the processes reading one file together need of each other: `Group`, the two
collective operations (every process gathers a small object from each, `allgather`; every
process sends an array to each, `alltoall`), and `in_threads`, a group of N simulated
processes in one process (threads), for tests and for reasoning about N ranks on one machine;
and `partners`, the order in which a process exchanges with each other one in an alltoall made
of pairwise sends and receives (a round-robin schedule: in each round every process has one
partner, so all pairs of a round exchange at once and an alltoall takes N - 1 rounds for N
even, N for N odd).

ParaView's implementation over its vtkMultiProcessController is
`meshio_course.paraview.collective`; any other (mpi4py, say) needs only these two calls.
"""
from __future__ import annotations

import threading
from collections.abc import Callable
from typing import Any, Protocol, TypeVar

import numpy as np

__all__ = ["Group", "in_threads", "partners"]

T = TypeVar("T")


class Group(Protocol):
    """The processes reading one file: this one is `rank` of `size`.  Every process calls
    each operation, in the same order."""
    rank: int
    size: int

    def allgather(self, value: Any) -> list[Any]:
        """Every process's `value` (small, picklable), in rank order."""
        ...

    def alltoall(self, arrays: list[np.ndarray]) -> list[np.ndarray]:
        """Send arrays[d] (one dtype for all, any shape) to each process d; the arrays each
        process sent here, in rank order, flat, in that dtype (the one sent to itself may be
        a view of arrays[rank])."""
        ...


def partners(rank: int, size: int) -> list[int]:
    """The other processes in the order process `rank` of `size` exchanges with them.

    The circle method of a round-robin tournament: for odd `size`, in round k (0 <= k < size)
    the partner of r is (k - r) mod size, and r sits the round out where that is r itself;
    for even `size`, the schedule of the first size - 1 processes, where the one that would
    sit out meets the last process instead.  Each round is a matching (if a meets b, b meets
    a), and every pair meets once."""
    odd = size if size % 2 else size - 1
    if rank == odd:                             # the last of an even group: each round's sitter
        return [k * (odd + 1) // 2 % odd for k in range(odd)]
    out = []
    for k in range(odd):
        p = (k - rank) % odd
        if p != rank:
            out.append(p)
        elif odd != size:
            out.append(odd)
    return out


class _Threads:
    """One simulated process of a group of threads."""

    def __init__(self, rank: int, shared: _Shared):
        self.rank = rank
        self.size = shared.size
        self.shared = shared

    def allgather(self, value: Any) -> list[Any]:
        return self.shared.exchange(self.rank, value)

    def alltoall(self, arrays: list[np.ndarray]) -> list[np.ndarray]:
        sent = self.shared.exchange(self.rank, [np.array(a).reshape(-1) for a in arrays])
        return [sent[s][self.rank] for s in range(self.size)]


class _Shared:
    def __init__(self, size: int):
        self.size = size
        self.slots: list[Any] = [None] * size
        self.barrier = threading.Barrier(size)

    def exchange(self, rank: int, value: Any) -> list[Any]:
        self.slots[rank] = value
        self.barrier.wait()
        out = list(self.slots)
        self.barrier.wait()
        return out


def in_threads(size: int, work: Callable[[Group], T]) -> list[T]:
    """Run work(group) as `size` simulated processes (threads), each with its own group;
    their results in rank order.  An exception in any is raised here (the first by rank),
    after all have ended (a process that fails must fail where the others do too, or they
    would wait for it: a real group hangs; this one breaks its barrier and says so)."""
    shared = _Shared(size)
    results: list[Any] = [None] * size
    errors: list[BaseException | None] = [None] * size

    def one(rank: int) -> None:
        try:
            results[rank] = work(_Threads(rank, shared))
        except BaseException as e:  # noqa: B036 - carried to the caller
            errors[rank] = e
            shared.barrier.abort()

    threads = [threading.Thread(target=one, args=(r,)) for r in range(size)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for e in errors:
        if e is not None and not isinstance(e, threading.BrokenBarrierError):
            raise e
    for e in errors:
        if e is not None:
            raise e
    return results
