"""A plan from Python is the plan dlm-plan makes: same command, scenario, start and seed.

Each case runs the built CLI (`dlm-plan --json - --seed N`) and the bindings
with the same inputs, and compares every field of the CLI's JSON that does
not depend on the clock: status, texts and words, parts, start and goals,
the path, prior and sample count, clearance and margin, the optimiser's
iterations. Paths compare exactly: JSON carries every double round-trip.
Ipopt's wall clock per solve, the one limit under which two runs could differ
(a solve cut short under load), is set far on both sides.
"""

import json
import subprocess

import numpy as np
import pytest
import s2t
from conftest import MODEL, env_path, scenario

CASES = [
    # (scenario, command, seed, extra CLI flags, the same as Planner options)
    ("single_target_one_obstacle", "move forward five meters", 0, [], {}),
    ("single_target_clear", "turn left and go forward two meters", 0, [], {}),
    ("single_target_three_obstacles", "move forward seven meters", 3, ["--margin", "0.2"], {"safety_margin": 0.2}),
    ("two_targets_clear", "turn right and go forward two meters", 1, ["--kinematics", "differential", "--samples", "8"],
     {"kinematics": "differential", "samples": 8}),
    ("two_targets_clear", "what a lovely day", 0, [], {}),
]


def cli_plan(name, command, seed, flags):
    out = subprocess.run(
        [str(env_path("S2T_BIN_DIR") / "dlm-plan"), "--scenario", scenario(name), "--command", command,
         "--seed", str(seed), "--json", "-", "--model", str(MODEL), "--timeout", "60",
         *flags],
        capture_output=True, text=True, check=False)
    assert out.returncode in (0, 3, 4), out.stderr
    return json.loads(out.stdout)


def pose(value):
    return None if value is None else list(value)


@pytest.mark.parametrize("name, command, seed, flags, options", CASES, ids=[c[0] + ":" + c[1] for c in CASES])
def test_python_plans_as_the_cli(model, name, command, seed, flags, options):
    cli = cli_plan(name, command, seed, flags)
    world = s2t.World.from_scenario(scenario(name))
    r = s2t.Planner(world, model, timeout_s=60.0, **options).plan(command, seed=seed)

    assert r.status.text == cli["status"]
    assert r.command == cli["command"]
    assert r.standardized == cli["standardized"]
    assert r.ignored_words == cli["ignored_words"]
    assert r.mapped_words == cli["mapped_words"]
    assert [{"standardized": p["standardized"], "goal": list(p["goal"])} for p in r.parts] == cli["parts"]
    assert list(r.start) == cli["start"]
    assert pose(r.goal) == cli["goal"]
    assert pose(r.command_goal) == cli["command_goal"]
    assert r.goal_adjusted == cli["goal_adjusted"]
    np.testing.assert_array_equal(r.path, np.array(cli["path"], dtype=float).reshape(-1, 3))
    np.testing.assert_array_equal(r.prior, np.array(cli["prior"], dtype=float).reshape(-1, 3))
    assert r.samples.shape[0] == cli["samples"]
    assert r.prior_was_free == cli["prior_was_free"]
    assert r.optimizer_iterations == cli["optimizer_iterations"]
    assert r.min_clearance_m == cli["min_clearance_m"]
    assert r.safety_margin == cli["safety_margin"]
    assert r.margin_met == cli["margin_met"]
    # The CLI also times loading and building its map ("map"): a Python World is built before.
    assert set(r.timing_ms) == set(cli["timing_ms"]) - {"map"}
    if not r.ok:
        assert r.error == cli["error"]
