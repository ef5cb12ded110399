"""The processes of a ParaView run (pvbatch or pvserver under MPI) as a
`meshio_course.course.collective.Group`, over VTK's global vtkMultiProcessController:
`allgather` of small picklable objects (AllGatherV of their pickled bytes) and `alltoall` of
arrays (Send and Receive pair by pair, in the round-robin order of
`meshio_course.course.collective.partners`: in each round every process has one partner, all
pairs of a round exchange at once, N - 1 rounds for N even; within a pair the lower rank sends
first, so no two processes wait on each other).

`group_for(piece, pieces)` is the group where the pipeline's piece request matches the
controller (piece k of N in process k of N), else None (then each process reads alone).
"""
from __future__ import annotations

import pickle
from typing import Any

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_UNSIGNED_CHAR, vtkIdTypeArray, vtkUnsignedCharArray
from vtkmodules.vtkParallelCore import vtkMultiProcessController

from ..course.collective import partners

__all__ = ["ControllerGroup", "group_for"]

_TAG = 48213


def _bytes_array(data: np.ndarray) -> Any:
    flat = np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    arr = numpy_to_vtk(flat, deep=False, array_type=VTK_UNSIGNED_CHAR)
    arr._numpy_reference = flat
    return arr


class ControllerGroup:
    """The processes of a vtkMultiProcessController."""

    def __init__(self, controller: Any):
        self.controller = controller
        self.rank = int(controller.GetLocalProcessId())
        self.size = int(controller.GetNumberOfProcesses())

    def allgather(self, value: Any) -> list[Any]:
        payload = np.frombuffer(pickle.dumps(value), dtype=np.uint8)
        length, lengths = vtkIdTypeArray(), vtkIdTypeArray()
        length.InsertNextValue(payload.shape[0])
        self.controller.AllGather(length, lengths)
        recv = vtkUnsignedCharArray()
        self.controller.AllGatherV(_bytes_array(payload), recv)
        data = vtk_to_numpy(recv).tobytes() if recv.GetNumberOfTuples() else b""
        ends = np.cumsum(vtk_to_numpy(lengths))
        return [pickle.loads(data[int(e) - int(k):int(e)]) for e, k in zip(ends, vtk_to_numpy(lengths))]

    def alltoall(self, arrays: list[np.ndarray]) -> list[np.ndarray]:
        dtype = np.result_type(*arrays) if arrays else np.dtype(np.float64)
        out: list[np.ndarray] = [np.zeros(0, dtype)] * self.size
        out[self.rank] = np.asarray(arrays[self.rank], dtype=dtype).reshape(-1)     # no copy where none is needed
        for other in partners(self.rank, self.size):
            first_send = self.rank < other
            for step in (0, 1):
                if (step == 0) == first_send:
                    self.controller.Send(_bytes_array(np.asarray(arrays[other], dtype=dtype)), other, _TAG)
                else:
                    got = vtkUnsignedCharArray()
                    self.controller.Receive(got, other, _TAG)
                    raw = vtk_to_numpy(got) if got.GetNumberOfTuples() else np.zeros(0, np.uint8)
                    out[other] = raw.view(dtype)       # over the received array's memory, which it keeps
        return out


def group_for(piece: int, pieces: int) -> ControllerGroup | None:
    """The group of this run's processes when piece `piece` of `pieces` is this process's
    share of a read by all of them; None otherwise (one process, or another split)."""
    controller = vtkMultiProcessController.GetGlobalController()
    if controller is None or pieces < 2:
        return None
    group = ControllerGroup(controller)
    return group if (group.size, group.rank) == (pieces, piece) else None
