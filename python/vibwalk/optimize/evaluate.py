"""One evaluation: a run of the scenario with a candidate's parameters, scored. A plain
module-level function of picklable data, so that Dask workers can run it."""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass
from typing import List

from .objective import Evaluation, score
from .spec import Term

__all__ = ["Task", "evaluate", "format_value"]


def format_value(v: float) -> str:
    """The shortest text that reads back as the same double (as vibwalk writes numbers)."""
    return float.__repr__(float(v))


@dataclass
class Task:
    scenario: str
    sets: List[str]  # "key=value", in order
    terms: List[Term]
    duration: float  # [s]
    fall_cost: float


def evaluate(task: Task) -> Evaluation:
    from .. import _core  # imported here: a Dask worker imports vibwalk on first use

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        raw = _core.run(task.scenario, "", task.sets)  # nothing written
    return score(task.terms, json.loads(raw["summary"]), task.duration, task.fall_cost)
