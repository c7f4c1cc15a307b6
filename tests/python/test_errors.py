"""The project's C++ error types arrive as s2t exceptions with their message."""

import pytest
import s2t


def test_error_classes_form_one_hierarchy():
    for cls in (s2t.MapError, s2t.ModelError, s2t.TokenizerError, s2t.AudioError, s2t.RecognizerError):
        assert issubclass(cls, s2t.Error)
    assert issubclass(s2t.Error, Exception)
    assert not issubclass(s2t.Error, (ValueError, TypeError))


def test_a_map_error_carries_source_and_problem(tmp_path):
    missing = str(tmp_path / "nowhere.json")
    with pytest.raises(s2t.MapError) as caught:
        s2t.World.from_scenario(missing)
    e = caught.value
    assert e.source == missing
    assert e.problem
    assert str(e).startswith(missing + ": ")


def test_a_field_error_names_the_field(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"format": "s2t-scenario", "version": 1, "name": "x", "colour": 3}')
    with pytest.raises(s2t.MapError) as caught:
        s2t.World.from_scenario(str(bad))
    assert caught.value.source == str(bad)
    assert str(bad) in str(caught.value)


def test_a_model_error_names_the_file(tmp_path):
    junk = tmp_path / "junk.model"
    junk.write_bytes(b"not a model at all")
    with pytest.raises(s2t.ModelError) as caught:
        s2t.load_model(str(junk))
    assert caught.value.source == str(junk)
    with pytest.raises(s2t.ModelError):
        s2t.load_model(str(tmp_path / "missing.model"))
