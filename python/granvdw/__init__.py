"""granvdw: the per-frame and per-run analysis of granvdw-analyze in Python.

    import granvdw
    traj = granvdw.open("run.h5")
    fa = granvdw.FrameAnalysis(traj.box(-1), traj.diameter).compute(traj[-1], box=traj.box(-1))
    fa.q6, fa.phi_loc, fa.Q6, fa.frame_values["phi_pmax"]
    granvdw.classify("run.h5")["label"]

See docs/python.md; the extension (_granvdw) holds the C++ code the CLI runs.
"""
from ._granvdw import (  # noqa: F401
    Box,
    Error,
    FrameAnalysis,
    Trajectory,
    __version__,
    classify,
    get_num_threads,
    open,
    set_num_threads,
)

# Not "open": `from granvdw import *` must not shadow the builtin.
__all__ = ["Box", "Error", "FrameAnalysis", "Trajectory", "classify", "get_num_threads", "set_num_threads"]
