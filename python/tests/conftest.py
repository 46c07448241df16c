"""Fixtures of the Python package's tests: the source tree's test data, the hernav binary, and a
tiny trained run folder (the whole pipeline on tests/data/tiny.yaml, about 2 s)."""
import json
import os
import subprocess

import pytest

SOURCE = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
TEST_DATA = os.path.join(SOURCE, "tests", "data")
TINY = os.path.join(TEST_DATA, "tiny.yaml")
SMALL_ROOM = os.path.join(TEST_DATA, "small_room", "scene.yaml")


def binary():
    path = os.environ.get("HERNAV_BINARY") or os.path.join(SOURCE, "build", "bin", "hernav")
    if not os.access(path, os.X_OK):
        pytest.skip(f"the hernav binary is not built ({path}; ctest sets HERNAV_BINARY)")
    return path


def run_cli(*args, check=True):
    return subprocess.run([binary(), *args], capture_output=True, text=True, check=check)


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """A run folder with a trained encoder and agent, and `hernav eval --json` of 20 episodes."""
    run = str(tmp_path_factory.mktemp("tiny") / "run")
    for stage in ("collect", "train-ae", "train"):
        run_cli(stage, TINY, "--run-dir", run)
    metrics = json.loads(run_cli("eval", TINY, "--run-dir", run, "--episodes", "20", "--json").stdout.splitlines()[-1])
    return run, metrics


@pytest.fixture(autouse=True)
def room_cache(tmp_path, monkeypatch):
    """Generated rooms go to a folder of the test's own."""
    monkeypatch.setenv("HERNAV_CACHE_DIR", str(tmp_path / "cache"))
