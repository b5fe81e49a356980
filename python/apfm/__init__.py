"""APFM Plotter from Python: runs, fields, simulations and evaluations.

The same readers, planners and simulator as the `apfm` command line and the plotter:

    import apfm
    run = apfm.load("my_bag/")                 # a bag, a recording or a paper-node file
    run.time_s, run.pose, run.scan(0).ranges   # NumPy arrays
    sol = apfm.solve(run.scan(0), kernel="gaussian")
    sim = apfm.simulate("paper_room.json", threshold=0.8)
    rows = apfm.evaluate("rooms/", methods=["laplace", "apf"])

Errors are apfm.Error (a ValueError) with the command line's one-line message. The GIL is
released while the C++ code works, so threads and Dask workers run in parallel.
"""

import numpy  # noqa: F401  (the arrays are NumPy's: imported once, here, not at the first array)

from ._apfm import (
    Error,
    Run,
    Scan,
    Solution,
    __version__,
    evaluate,
    load,
    resolve,
    simulate,
    solve,
)

Error.__doc__ = (
    "A bad file, parameter or argument: the one-line message `apfm` prints "
    "(\"<file>: <place>: <what is wrong>\"). A subclass of ValueError."
)

__all__ = [
    "Error",
    "Run",
    "Scan",
    "Solution",
    "evaluate",
    "load",
    "resolve",
    "simulate",
    "solve",
]
