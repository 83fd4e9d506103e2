"""vibwalk.Simulation: a run stepped from Python, for controllers in the loop."""

from __future__ import annotations

import os
from typing import Any, Mapping, Optional

from . import _core
from ._values import assignments
from .runs import PathLike

__all__ = ["Simulation"]


class Simulation(_core.Simulation):
    """A scenario's run, stepped from Python.

        sim = vibwalk.Simulation("models/scenarios/default.xml", duration=2)
        while not sim.done:
            sim.step(10)
            x = sim.channels()["com.z"]

    The same setup, loop and stopping rules as vibwalk.run: stepped to the end without
    set_excitations it records the same channels (history()). The scenario's duration
    ends the run; set `duration=` for longer. Members: step(n), reset(), time, steps,
    substep, total_steps, duration, done, end, message, fell, channels(), history(),
    units, state, state_names, platform, muscle_names, excitations,
    set_excitations(array), warnings.

    Raises vibwalk.InputError on bad input, as vibwalk.run does.
    """

    def __init__(
        self,
        scenario_path: PathLike,
        overrides: Optional[Mapping[str, Any]] = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(os.fspath(scenario_path), assignments(overrides, kwargs))

    def __repr__(self) -> str:
        return (
            f"<vibwalk.Simulation t = {self.time:.4g} s of {self.duration:.4g} s, {self.end}>"
        )
