"""The shipped agent (models/general/), as a new user meets it on a fresh clone: hernav eval runs
it with the folder's own config and writes its report elsewhere, and load_agent, fed the heading
and the depth image it was trained on, replays that evaluation's episodes exactly."""
import json
import os

import numpy as np

import hernav
from hernav import _hernav
from conftest import SOURCE, run_cli

MODEL = os.path.join(SOURCE, "models", "general")
KITCHEN = os.path.join(SOURCE, "scenes", "kitchen", "scene.yaml")


def test_the_shipped_agent_replays_hernav_eval_from_python(tmp_path):
    episodes = 20
    out = tmp_path / "eval"
    metrics = json.loads(run_cli("eval", "--run-dir", MODEL, "--scene", KITCHEN, "--episodes", str(episodes),
                                 "--output", str(out), "--json").stdout.splitlines()[-1])
    assert (out / "episodes.csv").is_file()
    assert not os.path.exists(os.path.join(MODEL, "eval")), "the shipped folder stays as committed"

    agent = hernav.load_agent(MODEL)
    assert agent.sees_heading and agent.sees_depth
    env = hernav.Env(KITCHEN, os.path.join(MODEL, "config.resolved.yaml"), depth=True,
                     task__collision_ends_episode=True)
    outcomes = []
    for k in range(episodes):
        obs, info = env.reset(seed=_hernav.stream_seed(12345, k))
        agent.reset()
        while True:
            obs, _, terminated, truncated, info = env.step(agent.act(obs, heading=info["pose"][2]))
            if terminated or truncated:
                outcomes.append((info["success"], info["collision"] and not info["success"], truncated))
                break
    success, collision, timeout = np.array(outcomes, dtype=float).mean(0)
    assert (success, collision, timeout) == (metrics["success_rate"], metrics["collision_rate"],
                                             metrics["timeout_rate"])
    assert success >= 0.5, "an agent for rooms it never saw, in a hand-made kitchen"
