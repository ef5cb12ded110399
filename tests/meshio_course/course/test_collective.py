"""The simulated group: allgather and alltoall deliver in rank order, and a process that fails
breaks the group instead of leaving the others waiting."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.course.collective import in_threads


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
