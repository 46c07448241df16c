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


def test_agent_codes_are_the_shipped_agents_own_inputs():
    """What a peer learns from (experiments/generalisation/peer_sb3.py): the code through the agent's
    checkpoint transform (its 64 principal components, fitted on its training rooms, not on this
    one), then its depth strip, pooled from the env's own depth image."""
    config = os.path.join(MODEL, "config.resolved.yaml")
    agent_env = hernav.Env(KITCHEN, config, latents_from=MODEL, agent_codes=True, depth=True)
    raw_env = hernav.Env.sharing(agent_env)  # the same task: its codes are the agent's too
    assert raw_env._task is agent_env._task
    raw = hernav.Env(KITCHEN, config, latents_from=MODEL, depth=True)
    assert agent_env.observation_space["latent"].shape == (64 + 32,)
    assert raw.observation_space["latent"].shape == (512 + 32,)
    codes, raw_codes = [], []
    for k in range(40):
        obs, _ = agent_env.reset(seed=k)
        raw_obs, _ = raw.reset(seed=k)
        assert np.array_equal(obs["position"], raw_obs["position"])
        depth = obs["depth"]
        strip = np.minimum(depth.reshape(4, 16, 8, 8).min(axis=(1, 3)), 2.0) / 2.0
        np.testing.assert_allclose(obs["latent"][64:], strip.reshape(-1), rtol=0, atol=1e-6)
        np.testing.assert_array_equal(obs["latent"][64:], raw_obs["latent"][512:])
        codes.append(obs["latent"][:64])
        raw_codes.append(np.append(raw_obs["latent"][:512], 1.0))
    codes, raw_codes = np.array(codes, np.float64), np.array(raw_codes, np.float64)
    # An affine map of the raw code (the transform), fitted elsewhere: not zero-mean over this room.
    fit, *_ = np.linalg.lstsq(raw_codes, codes, rcond=None)
    assert np.abs(raw_codes @ fit - codes).max() < 1e-3 * np.abs(codes).max()
    assert np.abs(codes.mean(0)).max() > 0.1


def test_agent_codes_need_a_trained_run_and_refuse_standardizing_twice(tmp_path):
    import pytest

    with pytest.raises(hernav.HernavError, match="not both"):
        hernav.Env(KITCHEN, latents_from=MODEL, agent_codes=True, standardize_latents=True)
    with pytest.raises(hernav.HernavError, match="needs latents_from"):
        hernav.Env(KITCHEN, agent_codes=True)
