"""s2t.Model: the DLM alone, text in, robot-frame samples out."""

import numpy as np
import pytest


def test_samples_are_k_by_h_by_3_and_reach_the_goal(model):
    samples = model.sample("move forward five meters", k=8, seed=0)
    assert samples.dtype == np.float64
    assert samples.ndim == 3 and samples.shape[0] == 8 and samples.shape[2] == 3
    ends = samples[:, -1, :]
    np.testing.assert_allclose(np.median(ends[:, 0]), 5.0, atol=0.5)
    np.testing.assert_allclose(np.median(ends[:, 1]), 0.0, atol=0.5)


def test_the_same_seed_gives_the_same_samples(model):
    a = model.sample("turn left and go forward two meters", k=4, seed=3)
    b = model.sample("turn left and go forward two meters", k=4, seed=3)
    c = model.sample("turn left and go forward two meters", k=4, seed=4)
    np.testing.assert_array_equal(a, b)
    assert a.shape != c.shape or not np.array_equal(a, c)


def test_a_motion_says_everything(model):
    m = model.sample_motion("move forward two meters", k=6, seed=1)
    assert m.ok
    assert m.standardized == model.standardize("move forward two meters")
    assert m.samples.shape[0] == 6
    assert m.sample_lengths.shape == (6,)
    assert m.sample_lengths.max() == m.samples.shape[1]
    assert m.consensus.shape[1] == 3
    assert m.spread.shape == (m.consensus.shape[0],)
    assert len(m.parts) == 1 and m.parts[0]["goal"][0] == pytest.approx(2.0, abs=0.3)
    # A sample shorter than the longest holds its last pose.
    k = int(np.argmin(m.sample_lengths))
    n = int(m.sample_lengths[k])
    np.testing.assert_array_equal(m.samples[k, n:], np.repeat(m.samples[k, n - 1:n], m.samples.shape[1] - n, axis=0))


def test_not_a_motion_is_a_status_not_an_exception(model):
    m = model.sample_motion("what a lovely day", k=4)
    assert not m.ok
    assert m.status.name == "NOT_A_MOTION"
    assert m.message
    assert model.sample("what a lovely day", k=4).shape == (0, 0, 3)


def test_unknown_words_are_reported(model):
    m = model.sample_motion("amble forward two meters", k=2)
    assert any(w.startswith("amble") for w in m.mapped_words) or "amble" in m.ignored_words


@pytest.mark.parametrize("kwargs, words", [({"k": 0}, "k"), ({"k": 5000}, "k"), ({"ddim_steps": 0}, "ddim_steps")])
def test_out_of_range_options_are_value_errors(model, kwargs, words):
    with pytest.raises(ValueError, match=words):
        model.sample("move forward one meter", **kwargs)


def test_a_model_knows_its_file(model):
    assert model.path.endswith("dlm.model")
    assert model.parameter_count > 0


def test_threads_give_the_same_samples(model):
    # A part's samples split over two threads, and a sequence's parts one a thread.
    for command in ("move forward two meters", "turn left then move forward 2 meters"):
        one = model.sample(command, k=8, seed=5)
        two = model.sample(command, k=8, seed=5, threads=2)
        assert one.shape == two.shape
        np.testing.assert_allclose(one, two, atol=1e-4)


def test_a_thread_count_out_of_range_is_a_value_error(model):
    for bad in (0, -1, 17):
        with pytest.raises(ValueError, match="threads"):
            model.sample("move forward", threads=bad)
