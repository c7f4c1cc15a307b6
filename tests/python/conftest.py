"""Shared fixtures of the s2t Python tests.

CTest runs each test file with PYTHONPATH at the built module and these
variables set (tests/CMakeLists.txt): S2T_SOURCE_DIR, the source tree;
S2T_BIN_DIR, the built command-line programs; S2T_BUILD_DIR, the build tree.
A test that needs one that is not set is skipped, saying so.
"""

import os
import pathlib

import pytest
import s2t

SOURCE_DIR = pathlib.Path(os.environ.get("S2T_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SCENARIOS = SOURCE_DIR / "scenarios"
MODEL = SOURCE_DIR / "models" / "dlm.model"


def env_path(name):
    """The path in environment variable `name`, or skip the test."""
    value = os.environ.get(name)
    if not value:
        pytest.skip(f"{name} is not set (run the tests through ctest)")
    return pathlib.Path(value)


def scenario(name):
    return str(SCENARIOS / f"{name}.json")


@pytest.fixture(scope="session")
def model():
    return s2t.load_model(str(MODEL))


@pytest.fixture(scope="session")
def one_obstacle():
    return s2t.World.from_scenario(scenario("single_target_one_obstacle"))


@pytest.fixture(scope="session")
def planner(one_obstacle, model):
    # A generous timeout: a plan cut short by the clock is not the same plan twice.
    return s2t.Planner(one_obstacle, model, timeout_s=60.0)
