"""cmake --install puts an importable package into the prefix's dist-packages."""

import os
import subprocess
import sys

from conftest import BUILD, ROOT


def test_install_gives_an_importable_package(tmp_path):
    prefix = tmp_path / "prefix"
    p = subprocess.run(["cmake", "--install", str(BUILD), "--prefix", str(prefix)],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    v = sys.version_info
    site = prefix / "lib" / f"python{v.major}.{v.minor}" / "dist-packages"
    assert (site / "vibwalk" / "__init__.py").is_file()
    assert (site / "vibwalk" / "_core.pyi").is_file()
    assert (site / "vibwalk" / "py.typed").is_file()
    env = {k: val for k, val in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import vibwalk; r = vibwalk.run('models/scenarios/default.xml', duration=0.05, "
            "**{'snapshots.times': ''}); print(vibwalk.__file__, r.end)")
    p = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith(str(site)) and p.stdout.rstrip().endswith("finished")
