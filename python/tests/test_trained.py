"""A run's agent from Python: replayed on hernav eval's own episodes (the same seeds), it takes
the same actions and reaches the same metrics as the command line."""
import json
import shutil

import numpy as np
import pytest

import hernav
from hernav import _hernav
from conftest import SMALL_ROOM, TINY, run_cli


def replay_eval(run, episodes, observation, depth=False):
    """hernav eval's episodes (rl.eval.seed 12345, the thesis's protocol) acted by load_agent."""
    kwargs = {"latents_from": run} if observation == "latent" else {}
    env = hernav.Env(SMALL_ROOM, TINY, task__collision_ends_episode=True, depth=depth, **kwargs)
    agent = hernav.load_agent(run)
    outcomes, actions = [], np.zeros(agent.action_count, int)
    for k in range(episodes):
        obs, info = env.reset(seed=_hernav.stream_seed(12345, k))
        agent.reset()
        while True:
            action = agent.act(obs, heading=info["pose"][2] if agent.sees_heading else None)
            actions[action] += 1
            obs, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                outcomes.append((info["success"], info["collision"] and not info["success"], truncated))
                break
    return np.array(outcomes, dtype=float), actions


def retrained(tiny_run, tmp_path, *keys):
    """The tiny run's agent trained again with `keys` (--set), and hernav eval --json of 20 of
    its episodes with them."""
    run = str(tmp_path / "run")
    shutil.copytree(tiny_run[0], run)
    sets = [arg for key in keys for arg in ("--set", key)]
    run_cli("train", TINY, "--run-dir", run, "--restart", *sets)
    metrics = json.loads(run_cli("eval", TINY, "--run-dir", run, "--episodes", "20", "--json",
                                 *sets).stdout.splitlines()[-1])
    return run, metrics


def test_the_agent_replays_hernav_evals_episodes_exactly(tiny_run):
    run, metrics = tiny_run
    for observation in ("rgb", "latent"):
        outcomes, actions = replay_eval(run, metrics["episodes"], observation)
        success, collision, timeout = outcomes.mean(0)
        assert (success, collision, timeout) == (metrics["success_rate"], metrics["collision_rate"],
                                                 metrics["timeout_rate"])
        assert actions.tolist() == metrics["action_counts"]


def test_an_agent_on_principal_components_takes_the_encoders_whole_code(tiny_run, tmp_path):
    """rl.train.latent_components: the agent's network sees 4 of the code's 16 numbers, and
    load_agent projects the encoder's code itself, so it still replays hernav eval exactly."""
    run, metrics = retrained(tiny_run, tmp_path, "rl.train.latent_components=4")
    # The run's agent is another network than the config's without the key: one clear line.
    refused = run_cli("eval", TINY, "--run-dir", run, "--episodes", "2", check=False)
    assert refused.returncode != 0 and "made for another network" in refused.stderr
    for observation in ("rgb", "latent"):
        outcomes, actions = replay_eval(run, metrics["episodes"], observation)
        assert tuple(outcomes.mean(0)) == (metrics["success_rate"], metrics["collision_rate"],
                                           metrics["timeout_rate"])
        assert actions.tolist() == metrics["action_counts"]


def test_an_agent_with_the_visit_memory_keeps_its_path_and_replays_hernav_eval(tiny_run, tmp_path):
    """rl.visit_memory: load_agent keeps the episode's positions itself (and needs the heading), so
    it takes hernav eval's actions exactly; reset() forgets the path."""
    run, metrics = retrained(tiny_run, tmp_path, "rl.visit_memory=true")
    agent = hernav.load_agent(run)
    assert agent.sees_heading
    with pytest.raises(_hernav.HernavError, match="needs its heading"):
        agent.act(hernav.Env(SMALL_ROOM, TINY).reset(seed=1)[0])
    outcomes, actions = replay_eval(run, metrics["episodes"], "rgb")
    assert tuple(outcomes.mean(0)) == (metrics["success_rate"], metrics["collision_rate"], metrics["timeout_rate"])
    assert actions.tolist() == metrics["action_counts"]


def test_an_agent_with_the_maps_way_builds_its_map_and_replays_hernav_eval(tiny_run, tmp_path):
    """rl.map_way: load_agent maps the depth images itself, from the positions it is given, as
    hernav eval's precomputed closed moves do, so it takes the same actions; it needs depth."""
    run, metrics = retrained(tiny_run, tmp_path, "rl.map_way=true")
    agent = hernav.load_agent(run)
    assert agent.sees_depth and agent.sees_heading
    obs, info = hernav.Env(SMALL_ROOM, TINY).reset(seed=1)
    with pytest.raises(_hernav.HernavError, match="sees depth"):
        agent.act(obs, heading=info["pose"][2])
    outcomes, actions = replay_eval(run, metrics["episodes"], "rgb", depth=True)
    assert tuple(outcomes.mean(0)) == (metrics["success_rate"], metrics["collision_rate"], metrics["timeout_rate"])
    assert actions.tolist() == metrics["action_counts"]


def test_an_env_gives_a_peer_the_maps_way_and_following_it_reaches_the_goal(tiny_run, tmp_path):
    """latents_from a run with rl.map_way: the env's TaskEnv.way() is the agent's own way (what
    peer_sb3.py feeds a peer). A walker that only follows it, turning towards the cell it names and
    moving when it faces it, reaches most goals of the small room, collisions fatal; a run without
    the way says so in one line."""
    run, _ = retrained(tiny_run, tmp_path, "rl.map_way=true", "rl.train.episodes=2")
    env = hernav.Env(SMALL_ROOM, TINY, latents_from=run, depth=True, task__collision_ends_episode=True)
    assert env._task.has_way
    successes, episodes = 0, 40
    for k in range(episodes):
        env.reset(seed=k)
        while True:
            way = env._env.way()
            assert way.shape == (5,) and way.sum() == 1.0
            turn = int(np.argmax(way))  # ahead, right, behind, left, none known
            _, _, terminated, truncated, info = env.step({0: 0, 1: 2, 2: 2, 3: 1, 4: 2}[turn])
            if terminated or truncated:
                successes += info["success"]
                break
    assert successes >= 0.8 * episodes, f"{successes} of {episodes}"
    plain = hernav.Env(SMALL_ROOM, TINY, latents_from=tiny_run[0])
    assert not plain._task.has_way
    with pytest.raises(_hernav.HernavError, match="no map's way"):
        plain.reset(seed=1)
        plain._env.way()


def test_the_agents_state_carries_through_an_episode_and_reset_clears_it(tiny_run):
    run, _ = tiny_run
    env = hernav.Env(SMALL_ROOM, TINY)
    agent = hernav.load_agent(run)
    obs, _ = env.reset(seed=3)
    agent.reset()
    agent.act(obs)
    first = agent.q_values
    agent.act(obs)
    assert not np.array_equal(first, agent.q_values)  # the LSTM moved on
    agent.reset()
    agent.act(obs)
    assert np.array_equal(first, agent.q_values)
