"""vibwalk: a muscle-driven human body on a mediolaterally vibrating platform.

    import vibwalk
    r = vibwalk.run("models/scenarios/default.xml", duration=2)
    r.channels["com.z"], r.units["com.z"], r.summary["measures"]

vibwalk.run and vibwalk.describe go through the same compile step as vibwalk-run
(docs/python.md); vibwalk.Simulation steps a run from Python; bad input raises
vibwalk.InputError with vibwalk-run's message.
"""

from ._core import (
    EXIT_BAD_INPUT,
    EXIT_DIVERGED,
    EXIT_FAILED,
    EXIT_FELL,
    EXIT_INTERRUPTED,
    EXIT_OK,
    InputError,
    __version__,
    commit,
)
from .result import Result
from .runs import describe, run
from .simulation import Simulation

__all__ = [
    "run",
    "describe",
    "Simulation",
    "Result",
    "InputError",
    "__version__",
    "commit",
    "EXIT_OK",
    "EXIT_FAILED",
    "EXIT_BAD_INPUT",
    "EXIT_DIVERGED",
    "EXIT_FELL",
    "EXIT_INTERRUPTED",
]
