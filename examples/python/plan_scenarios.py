#!/usr/bin/env python3
"""Plan one command on each of the paper's five bundled scenarios; write PNGs.

For each scenario the shipped DLM plans a command that leads the robot towards
the scenario's (first) target, from the scenario's start, with seed 0; the
picture of each plan goes to OUT/<scenario>.png and one line per plan is
printed (status, path length, clearance, time).

    PYTHONPATH=<prefix>/lib/python3/dist-packages \
        python3 plan_scenarios.py [--out DIR] [--model FILE] [--scenarios DIR]

The model and scenarios are found beside the script: in the source tree
(models/, scenarios/) or in the install prefix (share/s2t/). Exit code 0 when
every plan found a path, 1 otherwise.
"""

import argparse
import pathlib
import sys

import numpy as np
import s2t

# The paper's five trials (scenarios/README.md) and a command for each.
COMMANDS = {
    "single_target_clear": "move forward four meters then turn left and move forward three meters",
    "two_targets_clear": "move forward four meters",
    "single_target_one_obstacle": "move forward five meters",
    "single_target_three_obstacles": "move forward seven meters",
    "single_target_implicit": "go left three meters",
}


def data_dir():
    """The folder holding models/ and scenarios/, two levels above the script.

    That is the source tree for examples/python/ and <prefix>/share/s2t for
    the installed copy in <prefix>/share/s2t/examples/python/.
    """
    return pathlib.Path(__file__).resolve().parent.parent.parent


def main():
    root = data_dir()
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="out/python", help="folder for the PNGs (default: out/python)")
    parser.add_argument("--model", default=str(root / "models" / "dlm.model"), help="DLM model file")
    parser.add_argument("--scenarios", default=str(root / "scenarios"), help="folder of the scenario files")
    args = parser.parse_args()

    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    model = s2t.load_model(args.model)
    failures = 0
    for name, command in COMMANDS.items():
        world = s2t.World.from_scenario(str(pathlib.Path(args.scenarios) / f"{name}.json"))
        # Ten seconds, not the CLI's two: a script can wait, and the three obstacles take Ipopt a while.
        result = s2t.Planner(world, model, timeout_s=10.0).plan(command, start=world.start, seed=0)
        png = out / f"{name}.png"
        s2t.render_png(world, result, str(png))
        length = float(np.sum(np.linalg.norm(np.diff(result.path[:, :2], axis=0), axis=1))) if result.ok else 0.0
        clearance = f"{result.min_clearance_m:.2f} m" if result.ok else "-"
        print(f"{name}: \"{command}\" -> {result.status.text}, {length:.2f} m, clearance {clearance}, "
              f"{result.timing_ms['total']:.0f} ms -> {png}")
        failures += not result.ok
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
