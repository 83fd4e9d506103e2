"""vibwalk.optimize: CMA-ES over any scenario's --set keys (docs/optimization.md).

    python3 -m vibwalk.optimize OPT.xml --out DIR [--workers N | --dask ADDRESS] [--resume]

or from Python: vibwalk.optimize.optimize("OPT.xml", "DIR").
"""

from .driver import Interrupted, optimize
from .spec import SpecError, read_spec

__all__ = ["optimize", "read_spec", "SpecError", "Interrupted"]
