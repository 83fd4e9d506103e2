"""vibwalk.run and vibwalk.describe."""

from __future__ import annotations

import json
import os
import warnings
from typing import Any, Dict, Mapping, Optional, Union

from . import _core
from ._values import assignments
from .result import Result

__all__ = ["run", "describe"]

PathLike = Union[str, "os.PathLike[str]"]


def _warn(messages: str) -> None:
    for line in messages.splitlines():
        if line:
            warnings.warn(line, UserWarning, stacklevel=3)


def run(
    scenario_path: PathLike,
    out: Optional[PathLike] = None,
    overrides: Optional[Mapping[str, Any]] = None,
    **kwargs: Any,
) -> Result:
    """Runs a scenario (or a model file alone) as `vibwalk-run` does.

    Args:
        scenario_path: a scenario file (<vibwalk_scenario>) or a model file.
        out: an output folder; it gets channels.csv, channels.sto, summary.json and the
            scenario's snapshots, byte for byte as vibwalk-run writes them. None: nothing
            is written.
        overrides: {--set key: str, int, float or bool}, applied in order after the
            scenario's own <set> (e.g. {"platform.amplitude": 0.01}).
        **kwargs: more keys without dots, applied after `overrides` (e.g. duration=2).

    Returns:
        A Result. A run that diverges or falls returns its Result too (result.end).

    Raises:
        vibwalk.InputError: bad input; the message is vibwalk-run's stderr text.
        TypeError: a value that is not str, int, float or bool (it names the key).
        KeyboardInterrupt: Ctrl-C (the run stops at the next check, within ~2000 substeps).

    The GIL is released while the run steps: runs in threads run in parallel.
    """
    sets = assignments(overrides, kwargs)
    out_text = "" if out is None else os.fspath(out)
    if out is not None and out_text == "":
        raise _core.InputError("vibwalk-run: error: out is an empty path (None writes nothing)")
    raw = _core.run(os.fspath(scenario_path), out_text, sets)
    _warn(raw["messages"])
    return Result(raw, None if out is None else out_text)


def describe(
    model_path: PathLike, overrides: Optional[Mapping[str, Any]] = None, **kwargs: Any
) -> Dict[str, Any]:
    """The resolved model as a dict: the content of `vibwalk-run --describe MODEL.xml`.

    `overrides` (and keyword arguments) change it first, e.g.
    {"subject.height": 1.6, "subject.mass": 55}. Raises vibwalk.InputError on bad input
    (a scenario file too: describe takes a model file, as --describe does).
    """
    return json.loads(_core.describe(os.fspath(model_path), assignments(overrides, kwargs)))
