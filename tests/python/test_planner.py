"""s2t.Planner: configure once, plan many; statuses stay statuses, bad arguments raise."""

import math
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import s2t
from conftest import scenario


def test_a_plan_around_the_box_is_verified_and_keeps_its_clearance(planner, one_obstacle):
    r = planner.plan("move forward five meters", start=(1.5, 4.0, 0.0), seed=0)
    assert r.status in (s2t.Status.OK, s2t.Status.GOAL_ADJUSTED), r.error
    assert r.ok and r.error == ""
    assert r.path.dtype == np.float64 and r.path.ndim == 2 and r.path.shape[1] == 3
    np.testing.assert_allclose(r.path[0], (1.5, 4.0, 0.0), atol=1e-9)
    np.testing.assert_allclose(r.path[-1], r.goal, atol=1e-6)
    assert r.goal[0] == pytest.approx(6.5, abs=0.6)
    # The box stands in the way: the prior hits it, the answer goes round.
    assert not r.prior_was_free
    assert not one_obstacle.path_is_free(r.prior)
    assert one_obstacle.path_is_free(r.path)
    assert r.min_clearance_m > 0
    assert one_obstacle.clearance(r.path).min() >= r.min_clearance_m - 1e-9
    if r.margin_met:
        assert r.min_clearance_m >= r.safety_margin - 2e-3
    assert r.safety_margin == pytest.approx(0.15)
    assert r.standardized
    assert r.samples.shape[0] == 16 and r.samples.shape[2] == 3
    np.testing.assert_allclose(r.samples[:, 0, :2], np.tile([1.5, 4.0], (16, 1)), atol=1e-9)
    assert r.prior.shape[1] == 3
    assert set(r.timing_ms) == {"dlm", "planning", "optimization", "verification", "total"}
    assert r.timing_ms["total"] >= r.timing_ms["dlm"] > 0


def test_the_start_defaults_to_the_scenarios(planner):
    r = planner.plan("move forward one meter", seed=0)
    assert r.start == (1.5, 4.0, 0.0)


def test_the_same_seed_gives_the_same_path(planner):
    a = planner.plan("go forward three meters", seed=5)
    b = planner.plan("go forward three meters", seed=5)
    np.testing.assert_array_equal(a.path, b.path)
    np.testing.assert_array_equal(a.samples, b.samples)


def test_outcomes_are_statuses(planner, model):
    assert planner.plan("what a lovely day").status == s2t.Status.NOT_A_MOTION
    hit = planner.plan("move forward one meter", start=(4.0, 4.0, 0.0))
    assert hit.status == s2t.Status.START_IN_COLLISION
    assert not hit.ok and hit.error and hit.path.shape == (0, 3)
    assert hit.min_clearance_m is None and hit.margin_met is None
    outside = planner.plan("move forward one meter", start=(20.0, 4.0, 0.0))
    assert outside.status == s2t.Status.BAD_REQUEST
    assert outside.status.text == "bad request"
    assert s2t.Status.GOAL_ADJUSTED.text == "goal adjusted"


def test_a_goal_inside_the_box_is_adjusted(model):
    world = s2t.World.from_scenario(scenario("single_target_one_obstacle"))
    r = s2t.Planner(world, model, timeout_s=60.0).plan("move forward two and a half meters", seed=0)
    assert r.status == s2t.Status.GOAL_ADJUSTED, r.status
    assert r.goal_adjusted and r.goal != r.command_goal
    assert world.is_free(r.goal) and not world.is_free(r.command_goal)


@pytest.mark.parametrize("start, error", [
    ((1.5, float("nan"), 0.0), ValueError),
    ((1.5, 4.0), ValueError),
    ((1.5, 4.0, 0.0, 1.0), ValueError),
    ("1.5, 4, 0", TypeError),
    (np.zeros((1, 3)), ValueError),
])
def test_a_bad_start_raises_naming_it(planner, start, error):
    with pytest.raises(error, match="start"):
        planner.plan("move forward one meter", start=start)


def test_bad_plan_arguments_raise(planner):
    with pytest.raises(ValueError, match="samples"):
        planner.plan("move forward one meter", samples=0)
    with pytest.raises(ValueError, match="timeout_s"):
        planner.plan("move forward one meter", timeout_s=-1.0)
    with pytest.raises(TypeError):
        planner.plan("move forward one meter", seed=-1)


@pytest.mark.parametrize("options, error, words", [
    ({"safety_margn": 0.2}, TypeError, "unknown option 'safety_margn'"),
    ({"safety_margin": -0.1}, ValueError, "safety_margin"),
    ({"safety_margin": "wide"}, TypeError, "safety_margin"),
    ({"kinematics": "tank"}, ValueError, "kinematics"),
    ({"samples": 2.5}, TypeError, "samples"),
    ({"accept_free_prior": 1}, TypeError, "accept_free_prior"),
    ({"sample_threads": 0}, ValueError, "sample_threads"),
])
def test_bad_options_raise_naming_them(one_obstacle, model, options, error, words):
    with pytest.raises(error, match=words):
        s2t.Planner(one_obstacle, model, **options)


def test_options_are_kept_and_reported(one_obstacle, model):
    p = s2t.Planner(one_obstacle, model, safety_margin=0.2, kinematics="differential", samples=8, sample_threads=1)
    assert p.options["safety_margin"] == 0.2
    assert p.options["sample_threads"] == 1
    assert p.options["kinematics"] == "differential"
    assert p.options["timeout_s"] == 2.0
    assert p.world is one_obstacle and p.model is model
    r = p.plan("move forward two meters", timeout_s=60.0)
    assert r.ok and r.safety_margin == pytest.approx(0.2)
    assert r.samples.shape[0] == 8
    # Differential drive: each step moves along the heading, never sideways.
    step = np.diff(r.path, axis=0)
    sideways = -step[:, 0] * np.sin(r.path[:-1, 2]) + step[:, 1] * np.cos(r.path[:-1, 2])
    assert np.abs(sideways).max() < 0.02


def test_without_a_world_it_plans_in_free_space(model):
    r = s2t.Planner(None, model).plan("move forward two meters", start=(10.0, -3.0, math.pi / 2))
    assert r.ok and r.prior_was_free
    np.testing.assert_allclose(r.goal[:2], (10.0, -1.0), atol=0.3)


def test_a_planner_needs_a_model(one_obstacle):
    with pytest.raises(TypeError, match="model"):
        s2t.Planner(one_obstacle, None)


def test_planning_releases_the_gil(planner):
    """While one thread plans, Python code in another keeps running at much of its own pace."""

    def count_until(stop):
        ticks = 0
        while not stop():
            ticks += 1
        return ticks

    # The loop's pace alone, stopped the same way (an Event another thread sets).
    timer_done = threading.Event()
    timer = threading.Timer(0.05, timer_done.set)
    began = time.perf_counter()
    timer.start()
    alone = count_until(timer_done.is_set) / (time.perf_counter() - began)
    timer.join()

    done = threading.Event()

    def plan():
        # Plans for 0.2 s, so the test does not hinge on how fast one plan is.
        begun = time.perf_counter()
        while time.perf_counter() - begun < 0.2:
            planner.plan("move forward five meters", seed=1)
        done.set()

    worker = threading.Thread(target=plan)
    worker.start()
    started = time.perf_counter()
    ticks = count_until(done.is_set)
    elapsed = time.perf_counter() - started
    worker.join()
    # Released, the loop keeps its pace (measured 1.0 here); held through each call, the GIL
    # would let it run only between the calls, a switch interval (5 ms) per call of about
    # 20 ms (measured 0.25 with the release taken out of python/src/planner.cpp).
    assert elapsed > 0.15 and ticks > 0.45 * alone * elapsed, (elapsed, ticks / elapsed / alone)


# Four go round the box (OMPL and Ipopt), two are the DLM's prior as it is.
QUERIES = [("move forward five meters", 0), ("turn left and go forward two meters", 1),
           ("move forward five meters", 2), ("go forward three meters", 3),
           ("move forward four meters", 4), ("go a bit to the right", 5)]


def test_threads_plan_in_parallel_as_they_plan_in_turn(one_obstacle, model):
    # Ipopt's wall clock (1 s a solve by default) is the one limit that load could reach: set far.
    planner = s2t.Planner(one_obstacle, model, timeout_s=60.0)
    alone = [planner.plan(c, seed=s) for c, s in QUERIES]
    with ThreadPoolExecutor(max_workers=3) as pool:
        together = list(pool.map(lambda q: planner.plan(q[0], seed=q[1]), QUERIES))
    for a, b in zip(alone, together):
        assert a.status == b.status
        np.testing.assert_array_equal(a.path, b.path)
        np.testing.assert_array_equal(a.samples, b.samples)
        assert a.min_clearance_m == b.min_clearance_m
        assert a.optimizer_iterations == b.optimizer_iterations


def test_threads_sample_in_parallel_as_they_sample_in_turn(model):
    commands = ["move forward two meters", "turn right", "go left one meter", "move forward five meters"]
    alone = [model.sample(c, k=8, seed=7) for c in commands]
    with ThreadPoolExecutor(max_workers=4) as pool:
        together = list(pool.map(lambda c: model.sample(c, k=8, seed=7), commands))
    for a, b in zip(alone, together):
        np.testing.assert_array_equal(a, b)
