"""vibwalk: a muscle-driven human body on a mediolaterally vibrating platform.

    import vibwalk
    r = vibwalk.run("models/scenarios/default.xml", duration=2)
    r.channels["com.z"], r.units["com.z"], r.summary["measures"]

vibwalk.run and vibwalk.describe go through the same compile step as vibwalk-run
(docs/python.md); vibwalk.Simulation steps a run from Python; bad input raises
vibwalk.InputError with vibwalk-run's message.
"""

try:
    from . import _core  # noqa: F401
except ImportError as e:  # the source folder python/vibwalk, or a build for another Python
    raise ImportError(
        f"vibwalk: its extension vibwalk._core cannot be loaded here ({e}). Import the built "
        "package: PYTHONPATH=build/python /usr/bin/python3 (the build tree), or after "
        "`cmake --install build`; docs/python.md"
    ) from e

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
