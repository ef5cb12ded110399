"""The simulated group: allgather and alltoall deliver in rank order, and a process that fails
breaks the group instead of leaving the others waiting."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.course.collective import in_threads, partners


def test_allgather_and_alltoall_in_rank_order():
    def work(g):
        got = g.allgather((g.rank, "x" * g.rank))
        arrays = g.alltoall([np.full((d + 1, 2), 10 * g.rank + d) for d in range(g.size)])
        return got, [a.tolist() for a in arrays]

    results = in_threads(3, work)
    for rank, (got, arrays) in enumerate(results):
        assert got == [(0, ""), (1, "x"), (2, "xx")]
        assert arrays == [[10 * s + rank] * (2 * (rank + 1)) for s in range(3)]


def test_a_failing_process_fails_the_group():
    def work(g):
        if g.rank == 1:
            raise KeyError("one process")
        return g.allgather(g.rank)

    with pytest.raises(KeyError, match="one process"):
        in_threads(3, work)


@pytest.mark.parametrize("size", range(1, 12))
def test_partners_meet_every_other_process_once_in_rounds_of_pairs(size):
    order = [partners(r, size) for r in range(size)]
    for r in range(size):
        assert sorted(order[r]) == [p for p in range(size) if p != r]
    # played out with blocking pairwise exchanges: each step, every process whose next partner
    # also waits for it exchanges; all done in size - 1 steps (even) or size (odd), never stuck
    at = [0] * size
    steps = 0
    while any(at[r] < len(order[r]) for r in range(size)):
        ready = [r for r in range(size) if at[r] < len(order[r])
                 and at[order[r][at[r]]] < len(order[order[r][at[r]]])
                 and order[order[r][at[r]]][at[order[r][at[r]]]] == r]
        assert ready, f"stuck at step {steps}"
        for r in ready:
            at[r] += 1
        steps += 1
    assert steps <= (size - 1 if size % 2 == 0 else size)
