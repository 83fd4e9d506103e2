"""Shared fixtures of the Python tests: the project root, vibwalk-run, and running it."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("VIBWALK_BUILD_DIR", ROOT / "build")).resolve()
VIBWALK_RUN = Path(os.environ.get("VIBWALK_RUN", BUILD / "src/cli/vibwalk-run")).resolve()
SCENARIOS = ROOT / "models" / "scenarios"
DEFAULT = SCENARIOS / "default.xml"


def cli(*args, cwd=ROOT):
    """Runs vibwalk-run; returns (exit code, stdout, stderr)."""
    p = subprocess.run(
        [str(VIBWALK_RUN), *map(str, args)], cwd=cwd, capture_output=True, text=True
    )
    return p.returncode, p.stdout, p.stderr


def cli_run(scenario, out, sets=()):
    """vibwalk-run without its plots page (Python runs draw none: docs/python.md)."""
    args = [scenario, "--out", out, "--plots", "none"]
    for s in sets:
        args += ["--set", s]
    return cli(*args)


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    """Relative paths (the scenarios' models) as from the project root."""
    monkeypatch.chdir(ROOT)
