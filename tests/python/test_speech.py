"""Planner.plan_audio: a spoken command, heard as dlm-plan --audio hears it."""

import json
import shutil
import subprocess

import numpy as np
import pytest
import s2t
from conftest import MODEL, SOURCE_DIR, env_path, scenario

LM = SOURCE_DIR / "models" / "speech" / "commands.lm"
DICT = SOURCE_DIR / "models" / "speech" / "commands.dic"


@pytest.fixture(scope="module")
def spoken(tmp_path_factory):
    if not shutil.which("flite"):
        pytest.skip("flite is missing (scripts/setup.sh installs it)")
    wav = tmp_path_factory.mktemp("speech") / "forward.wav"
    subprocess.run(["flite", "-voice", "slt", "-t", "move forward three meters", "-o", str(wav)], check=True)
    return wav


@pytest.fixture(scope="module")
def speaking_planner(one_obstacle, model):
    return s2t.Planner(one_obstacle, model, timeout_s=60.0, language_model=str(LM),
                       dictionary=str(DICT))


def test_a_recording_is_planned_as_the_cli_plans_it(spoken, speaking_planner):
    command = [str(env_path("S2T_BIN_DIR") / "dlm-plan"), "--audio", str(spoken), "--scenario",
               scenario("single_target_one_obstacle"), "--json", "-", "--seed", "1", "--timeout", "60",
               "--model", str(MODEL), "--lm", str(LM), "--dict", str(DICT)]
    cli = json.loads(subprocess.run(command, capture_output=True, text=True, check=True).stdout)
    r = speaking_planner.plan_audio(str(spoken), seed=1)
    assert r.transcript == cli["transcript"]
    assert r.transcript_confidence == cli["transcript_confidence"]
    assert r.command == cli["command"]
    assert r.status.text == cli["status"]
    np.testing.assert_array_equal(r.path, np.array(cli["path"], dtype=float).reshape(-1, 3))
    assert "three" in r.transcript or "3" in r.standardized


def test_a_missing_or_broken_recording_is_an_audio_error(tmp_path, speaking_planner):
    with pytest.raises(s2t.AudioError) as caught:
        speaking_planner.plan_audio(str(tmp_path / "missing.wav"))
    assert caught.value.source == str(tmp_path / "missing.wav")
    broken = tmp_path / "broken.wav"
    broken.write_bytes(b"RIFF\x10\x00\x00\x00WAVEfmt ")
    with pytest.raises(s2t.AudioError):
        speaking_planner.plan_audio(str(broken))


def test_missing_speech_models_are_a_recognizer_error(tmp_path, spoken, one_obstacle, model):
    p = s2t.Planner(one_obstacle, model, language_model=str(tmp_path / "none.lm"), dictionary=str(DICT))
    with pytest.raises(s2t.RecognizerError, match="none.lm"):
        p.plan_audio(str(spoken))
