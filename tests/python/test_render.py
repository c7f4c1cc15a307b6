"""s2t.render_png: the picture dlm-plan --png draws."""

import pytest
import s2t

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def test_a_plan_is_drawn_on_its_world(tmp_path, planner, one_obstacle):
    r = planner.plan("move forward five meters", seed=0)
    png = tmp_path / "plan.png"
    width, height = s2t.render_png(one_obstacle, r, str(png))
    assert width > 100 and height > 100
    assert png.read_bytes()[:8] == PNG_MAGIC


def test_a_plan_without_a_world_is_drawn_around_its_paths(tmp_path, model):
    r = s2t.Planner(None, model).plan("move forward two meters", start=(0.0, 0.0, 0.0))
    png = tmp_path / "free.png"
    s2t.render_png(None, r, str(png))
    assert png.read_bytes()[:8] == PNG_MAGIC


def test_a_failed_plan_is_drawn_too(tmp_path, planner, one_obstacle):
    r = planner.plan("move forward one meter", start=(4.0, 4.0, 0.0))
    s2t.render_png(one_obstacle, r, str(tmp_path / "hit.png"))
    assert (tmp_path / "hit.png").read_bytes()[:8] == PNG_MAGIC


def test_an_unwritable_file_is_an_os_error(tmp_path, planner, one_obstacle):
    r = planner.plan("move forward one meter", seed=0)
    with pytest.raises(OSError, match="nowhere"):
        s2t.render_png(one_obstacle, r, str(tmp_path / "nowhere" / "plan.png"))
