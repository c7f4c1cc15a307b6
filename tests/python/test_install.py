"""The module installs with the rest and the example script runs from the install alone.

As README.md says: `cmake --install build --prefix PREFIX`, then with
PYTHONPATH=PREFIX/lib/python3/dist-packages the installed
PREFIX/share/s2t/examples/python/plan_scenarios.py plans the five bundled
scenarios and writes their PNGs, from a folder outside the source tree.
"""

import os
import subprocess
import sys

from conftest import env_path

SCENARIOS = ["single_target_clear", "two_targets_clear", "single_target_one_obstacle",
             "single_target_three_obstacles", "single_target_implicit"]


def test_the_installed_example_writes_five_pngs(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", str(env_path("S2T_BUILD_DIR")), "--prefix", str(prefix)], check=True,
                   capture_output=True)
    script = prefix / "share" / "s2t" / "examples" / "python" / "plan_scenarios.py"
    env = dict(os.environ, PYTHONPATH=str(prefix / "lib" / "python3" / "dist-packages"))
    work = tmp_path / "elsewhere"
    work.mkdir()
    run = subprocess.run([sys.executable, str(script), "--out", "pictures"], cwd=work, env=env,
                         capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stdout + run.stderr
    pngs = sorted(p.stem for p in (work / "pictures").glob("*.png"))
    assert pngs == sorted(SCENARIOS)
    for name in SCENARIOS:
        assert (work / "pictures" / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert name in run.stdout
