"""s2t.World: scenario, OctoMap and NumPy-grid maps, and the questions asked of them."""

import subprocess

import numpy as np
import pytest
import s2t
from conftest import env_path, scenario


def test_a_scenario_world_has_its_area_start_and_targets(one_obstacle):
    assert one_obstacle.name == "single_target_one_obstacle"
    assert one_obstacle.area == ((0.0, 0.0), (8.0, 8.0))
    assert one_obstacle.resolution == pytest.approx(0.05)
    assert one_obstacle.start == (1.5, 4.0, 0.0)
    np.testing.assert_array_equal(one_obstacle.targets, [[6.5, 4.0]])
    assert not one_obstacle.is_free_space


def test_is_free_and_clearance_see_the_box(one_obstacle):
    assert one_obstacle.is_free((1.5, 4.0, 0.0))
    assert not one_obstacle.is_free((4.0, 4.0, 0.0))  # the box's centre
    assert not one_obstacle.is_free((9.0, 4.0, 0.0))  # outside the area
    c = one_obstacle.clearance(np.array([[1.5, 4.0, 0.0], [4.0, 4.0, 0.0]]))
    assert c.shape == (2,)
    # The nearest wall of (1.5, 4) is the area's edge at x = 0 (a wall since issue 16), not the
    # box whose face is 1.85 m ahead of the body's front: the body's rear is at 1.15 m, and the
    # circle cover holds the body, so it is a little nearer than that.
    assert 1.0 < c[0] <= 1.15 + 0.01
    assert c[1] < 0


def test_path_is_free_checks_between_the_poses(one_obstacle):
    through = np.array([[1.5, 4.0, 0.0], [6.5, 4.0, 0.0]])  # two free ends, the box between
    assert not one_obstacle.path_is_free(through)
    assert one_obstacle.path_is_free(np.array([[1.5, 1.0, 0.0], [6.5, 1.0, 0.0]]))


def test_hidden_obstacles_can_be_left_out():
    late = scenario("single_target_late_obstacle")
    assert not s2t.World.from_scenario(late).is_free((4.0, 4.0, 0.0))
    assert s2t.World.from_scenario(late, known_at_start=True).is_free((4.0, 4.0, 0.0))


def test_an_octomap_file_is_a_world(tmp_path):
    bt = tmp_path / "one_obstacle.bt"
    subprocess.run([str(env_path("S2T_BIN_DIR") / "dlm-map"), "--scenario", scenario("single_target_one_obstacle"),
                    "--out", str(bt)], check=True, capture_output=True)
    world = s2t.World.from_octomap(str(bt))
    assert world.name == str(bt)
    assert world.start is None
    assert not world.is_free((4.0, 4.0, 0.0))
    assert world.is_free((1.5, 4.0, 0.0))
    truncated = tmp_path / "truncated.bt"
    truncated.write_bytes(bt.read_bytes()[:200])
    with pytest.raises(s2t.MapError, match="truncated.bt"):
        s2t.World.from_octomap(str(truncated))


def test_an_octomap_loader_refuses_a_scenario_file():
    with pytest.raises(s2t.MapError):
        s2t.World.from_octomap(scenario("single_target_clear"))


def wall_grid():
    """6 m x 4 m of 5 cm cells at (-1, -2), free, with a wall across x in [1.5, 2) for y below 1 m."""
    grid = np.zeros((80, 120), dtype=np.int8)
    grid[:60, 50:60] = 100
    return grid


def test_a_grid_is_a_world_in_rows_along_y():
    world = s2t.World.from_grid(wall_grid(), 0.05, (-1.0, -2.0))
    assert np.allclose(world.area, ((-1.0, -2.0), (5.0, 2.0)))
    assert not world.is_free((1.75, -1.0, 0.0))  # row 20 (y = -1), column 55 (x = 1.75): the wall
    assert world.is_free((1.75, 1.6, 0.0))  # above the wall's top at y = 1
    assert world.is_free((0.0, -1.0, 0.0))


def test_occupancy_gives_the_grid_back():
    world = s2t.World.from_grid(wall_grid(), 0.05, (-1.0, -2.0))
    grid, resolution, origin = world.occupancy()
    assert grid.dtype == np.int8
    assert resolution == pytest.approx(0.05)
    assert origin == pytest.approx((-1.0, -2.0))
    np.testing.assert_array_equal(grid, wall_grid())
    again = s2t.World.from_grid(*world.occupancy())
    np.testing.assert_array_equal(again.occupancy()[0], wall_grid())


def test_bool_and_unknown_cells():
    cells = np.zeros((40, 40), dtype=bool)
    cells[10:20, 10:20] = True
    world = s2t.World.from_grid(cells, 0.1, (0.0, 0.0))
    assert not world.is_free((1.5, 1.5, 0.0))
    assert set(np.unique(world.occupancy()[0])) == {0, 100}
    half = np.full((40, 40), -1, dtype=np.int32)
    half[:, :20] = 0
    grid = s2t.World.from_grid(half, 0.1, (0.0, 0.0)).occupancy()[0]
    np.testing.assert_array_equal(grid[:, :20], 0)
    np.testing.assert_array_equal(grid[:, 20:], -1)
    with pytest.raises(s2t.MapError, match="no cell is known"):
        s2t.World.from_grid(np.full((10, 10), -1), 0.1, (0.0, 0.0))


@pytest.mark.parametrize("array, error, words", [
    (np.zeros((10, 10), dtype=np.float64), TypeError, "dtype float64"),
    (np.zeros((10, 10, 2), dtype=np.int8), ValueError, "2 dimensions"),
    (np.zeros((0, 10), dtype=np.int8), ValueError, "empty"),
    ([[0, 1], [1, 0]], TypeError, "numpy array"),
])
def test_a_bad_grid_array_is_refused_naming_it(array, error, words):
    with pytest.raises(error, match=words) as caught:
        s2t.World.from_grid(array, 0.05, (0.0, 0.0))
    assert "array" in str(caught.value)


@pytest.mark.parametrize("resolution, origin, words", [
    (0.0, (0.0, 0.0), "resolution"),
    (float("nan"), (0.0, 0.0), "resolution"),
    (0.05, (float("nan"), 0.0), "origin"),
    (0.05, (0.0, 0.0, 0.0), "origin"),
])
def test_a_bad_resolution_or_origin_is_a_value_error(resolution, origin, words):
    with pytest.raises(ValueError, match=words):
        s2t.World.from_grid(np.zeros((10, 10), dtype=np.int8), resolution, origin)


@pytest.mark.parametrize("pose, error", [
    ((1.0, 2.0), ValueError),
    ((1.0, float("nan"), 0.0), ValueError),
    ((1.0, float("inf"), 0.0), ValueError),
    ("1,2,3", TypeError),
    (None, TypeError),
    (np.array(["a", "b", "c"]), TypeError),
])
def test_a_bad_pose_is_refused_naming_it(one_obstacle, pose, error):
    with pytest.raises(error, match="pose"):
        one_obstacle.is_free(pose)


def test_a_bad_path_is_refused_naming_it(one_obstacle):
    with pytest.raises(ValueError, match="N x 3"):
        one_obstacle.path_is_free(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="finite"):
        one_obstacle.clearance(np.array([[0.0, 0.0, np.nan]]))
    with pytest.raises(ValueError, match="step"):
        one_obstacle.path_is_free(np.zeros((2, 3)), step=0.0)


def test_free_space_is_free_everywhere_inside():
    world = s2t.World.free_space((10.0, -3.0, 0.0), size=8.0)
    assert world.is_free_space
    assert np.allclose(world.area, ((6.0, -7.0), (14.0, 1.0)))
    assert world.is_free((12.0, 0.0, 1.0))
