"""python3 -m vibwalk.optimize OPT.xml --out DIR: exit 0 done, 2 bad input, 130 interrupted
(DIR keeps the checkpoint: --resume continues)."""

import argparse
import sys

from .driver import Interrupted, optimize
from .spec import SpecError


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog="python3 -m vibwalk.optimize",
        description="CMA-ES over a scenario's --set keys (docs/optimization.md). Writes "
                    "DIR/history.csv, best.json, best.xml, convergence.png, checkpoint.pkl.")
    ap.add_argument("file", help="the optimization file (<vibwalk_optimization>)")
    ap.add_argument("--out", required=True, help="the output folder")
    ap.add_argument("--workers", type=int, default=0,
                    help="evaluations at once on this machine (default: every core)")
    ap.add_argument("--dask", metavar="ADDRESS",
                    help="evaluate on the Dask cluster at ADDRESS (tcp://host:8786)")
    ap.add_argument("--resume", action="store_true",
                    help="continue the interrupted optimization in DIR")
    ap.add_argument("--stop-after", type=int, default=0, metavar="G",
                    help="stop as if interrupted after generation G (for tests)")
    ap.add_argument("--quiet", action="store_true", help="no progress on stderr")
    a = ap.parse_args(argv)
    if a.workers < 0:
        ap.error(f"--workers must be >= 0, got {a.workers}")
    if a.dask and a.workers:
        ap.error("--workers and --dask exclude each other")
    try:
        optimize(a.file, a.out, workers=a.workers, dask=a.dask, resume=a.resume,
                 progress=None if a.quiet else sys.stderr, stop_after=a.stop_after)
    except SpecError as e:
        print(e, file=sys.stderr)
        return 2
    except Interrupted as e:
        print(f"vibwalk.optimize: {e}; {a.out}/checkpoint.pkl holds the last whole generation: "
              "--resume continues", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
