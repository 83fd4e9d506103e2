"""Result: what vibwalk.run returns."""

from __future__ import annotations

import json
from typing import Any, Dict, Optional

import numpy as np

__all__ = ["Result"]


class Result:
    """One run's channels, units and summary.

    Attributes:
        channels: {channel name: numpy array (one value per recorded sample)}, in the
            column order of channels.csv; "time" [s] first.
        units: {channel name: unit}, e.g. "deg" for joint angles.
        summary: summary.json's content as a dict (also when nothing was written).
        exit_code: what vibwalk-run would have returned (0 finished, 3 diverged, 4 fell,
            130 interrupted; vibwalk.EXIT_*).
        out: the output folder, or None.
        messages: the text vibwalk-run would have printed before its last line
            (warnings).
    """

    def __init__(self, raw: Dict[str, Any], out: Optional[str]) -> None:
        self.summary: Dict[str, Any] = json.loads(raw["summary"])
        self.exit_code: int = int(raw["exit_code"])
        self.messages: str = raw["messages"]
        self.out = out
        names = [c["name"] for c in self.summary["channels"]]
        self.units: Dict[str, str] = {c["name"]: c["unit"] for c in self.summary["channels"]}
        data = raw["data"]
        if data.shape[0] != len(names):  # no sample was recorded
            data = np.zeros((len(names), 0))
        self.channels: Dict[str, np.ndarray] = {n: data[i] for i, n in enumerate(names)}

    @property
    def end(self) -> str:
        """How the run ended: finished, diverged, fell, interrupted or failed."""
        return self.summary["end"]

    @property
    def measures(self) -> Dict[str, Any]:
        """summary["measures"] (the study's balance measures), {} when the run has none."""
        return self.summary.get("measures", {})

    def __repr__(self) -> str:
        rows = len(self.channels.get("time", ()))
        return (
            f"<vibwalk.Result {self.summary['scenario']!r}: {self.end}, exit {self.exit_code}, "
            f"{rows} samples x {len(self.channels)} channels>"
        )
