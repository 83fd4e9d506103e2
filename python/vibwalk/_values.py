"""Python values -> the `--set KEY=VALUE` texts vibwalk-run takes."""

from __future__ import annotations

import numbers
from typing import Any, Mapping, Optional

__all__ = ["assignments"]


def _text(key: str, value: Any) -> str:
    # bool first: it is an int subclass.
    if isinstance(value, (bool,)) or type(value).__name__ == "bool_":
        return "true" if value else "false"
    if isinstance(value, str):
        return value
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        # repr: the shortest text that reads back as the same double, as vibwalk writes.
        return float.__repr__(float(value))
    raise TypeError(
        f"key '{key}': expected str, int, float or bool, got {type(value).__name__}"
    )


def assignments(overrides: Optional[Mapping[str, Any]], kwargs: Mapping[str, Any]) -> list[str]:
    """`overrides` in their order, then the keyword arguments, as "key=value" texts."""
    out = []
    if overrides is not None:
        if not isinstance(overrides, Mapping):
            raise TypeError(
                f"overrides: expected a dict of --set keys, got {type(overrides).__name__}"
            )
        for key, value in overrides.items():
            if not isinstance(key, str):
                raise TypeError(f"overrides: keys are str, got {type(key).__name__} {key!r}")
            out.append(f"{key}={_text(key, value)}")
    for key, value in kwargs.items():
        out.append(f"{key}={_text(key, value)}")
    return out
