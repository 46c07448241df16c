"""hernav.Env and hernav.GoalEnv: seeding, the task's ends and rewards, observations and info."""
import numpy as np
import pytest

import hernav
from conftest import SMALL_ROOM, TINY

AHEAD, LEFT, RIGHT = 0, 1, 2


def rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    frames, rewards = [obs["rgb"].copy()], []
    for a in actions:
        obs, reward, terminated, truncated, _ = env.step(a)
        frames.append(obs["rgb"].copy())
        rewards.append(reward)
        if terminated or truncated:
            obs, _ = env.reset()
    return np.stack(frames), rewards


def test_the_same_seed_gives_the_same_episodes_and_another_seed_others():
    actions = np.random.default_rng(0).integers(0, 3, 60).tolist()
    env = hernav.Env("living_room")
    a, ra = rollout(env, 5, actions)
    b, rb = rollout(hernav.Env("living_room"), 5, actions)
    c, _ = rollout(env, 6, actions)
    assert np.array_equal(a, b) and ra == rb
    assert not np.array_equal(a, c)


def test_observations_follow_the_pose():
    env = hernav.Env(SMALL_ROOM, TINY)
    obs, info = env.reset(seed=1)
    assert obs["rgb"].shape == (32, 32, 3) and obs["rgb"].dtype == np.uint8
    assert np.allclose(obs["position"], info["pose"][:2]) and env.observation_space.contains(obs)
    # Four right turns come back to the same view; one turn shows another.
    views = [obs["rgb"]]
    for _ in range(4):
        obs, *_ = env.step(RIGHT)
        views.append(obs["rgb"])
    assert np.array_equal(views[0], views[4]) and not np.array_equal(views[0], views[1])
    assert obs["previous_action"] == RIGHT


def test_a_time_out_truncates_and_does_not_terminate():
    env = hernav.Env(SMALL_ROOM, TINY, task__max_steps=5)
    env.reset(seed=2)
    for step in range(1, 6):
        _, reward, terminated, truncated, info = env.step(LEFT)
        assert not terminated and truncated == (step == 5) and info["steps"] == step
        assert reward == pytest.approx(-0.5)  # a turn keeps the distance (eq. 3.2)


def test_a_collision_terminates_under_the_thesis_rule_and_not_under_ai2thors():
    for ends in (True, False):
        env = hernav.Env(SMALL_ROOM, TINY, task__collision_ends_episode=ends, task__max_steps=1000)
        env.reset(seed=3)
        for _ in range(200):  # walk ahead into a wall
            obs, reward, terminated, truncated, info = env.step(AHEAD)
            if info["collision"]:
                break
        assert info["collision"] and reward == -1.0 and not info["success"]
        assert terminated == ends and not truncated


def test_reaching_the_goal_terminates_with_success_and_reward_zero():
    env = hernav.Env(SMALL_ROOM, TINY)
    obs, info = env.reset(seed=4)
    goal = env.unwrapped._env.cell  # the start cell itself: any turn stays within the distance
    obs, info = env.reset(options={"start_pose": env.unwrapped._env.pose, "goal_cell": goal})
    assert info["shortest_path_m"] == 0.0
    obs, reward, terminated, truncated, info = env.step(LEFT)
    assert terminated and info["success"] and reward == 0.0 and info["distance"] == 0.0


def test_with_a_stop_action_only_stopping_at_the_goal_succeeds():
    env = hernav.Env(SMALL_ROOM, TINY, task__stop_action=True)
    stop = env.action_space.n - 1
    assert stop == 3  # the three thesis actions, then STOP
    env.reset(seed=4)
    here, pose = env.unwrapped._env.cell, env.unwrapped._env.pose
    env.reset(options={"start_pose": pose, "goal_cell": here})
    obs, reward, terminated, truncated, info = env.step(LEFT)
    assert not terminated and not info["success"], "within the distance, but it did not stop"
    turned = info["pose"].copy()
    obs, reward, terminated, truncated, info = env.step(stop)
    assert terminated and info["success"] and reward == 0.0
    assert np.array_equal(info["pose"], turned), "STOP leaves the pose as it is"
    obs, info = env.reset(seed=5)  # a drawn goal lies beyond the success distance
    assert info["distance"] > env.unwrapped._task.success_distance
    obs, reward, terminated, truncated, info = env.step(stop)
    assert terminated and not info["success"] and reward == -5.0
    with pytest.raises(hernav.HernavError, match="stop_action"):
        goal_env = hernav.GoalEnv(SMALL_ROOM, TINY, task__stop_action=True)
        obs, _ = goal_env.reset(seed=1)
        _, _, _, _, info = goal_env.step(AHEAD)
        goal_env.compute_reward(obs["achieved_goal"], obs["desired_goal"], info)


def test_an_episode_can_name_its_previous_action_and_envs_can_share_a_task():
    env = hernav.Env(SMALL_ROOM, TINY)
    env.reset(seed=2)
    pose, cell = env.unwrapped._env.pose, env.unwrapped._env.cell
    for previous in (0, 1, 2):
        obs, _ = env.reset(options={"start_pose": pose, "goal_cell": cell, "previous_action": previous})
        assert obs["previous_action"] == previous
    with pytest.raises(hernav.HernavError, match="previous_action"):
        env.reset(options={"start_pose": pose, "goal_cell": cell, "previous_action": 3})
    other = hernav.Env.sharing(env)
    assert other._task is env._task and other.observation_space == env.observation_space
    a, _ = env.reset(seed=9)
    b, _ = other.reset(seed=9)
    assert all(np.array_equal(a[k], b[k]) for k in a)
    other.step(AHEAD)  # its own episode: env's stays where it was
    assert np.array_equal(env.unwrapped._env.position, a["position"])


def test_shortest_path_is_a_lower_bound_on_any_successful_walk():
    env = hernav.Env(SMALL_ROOM, TINY, task__max_steps=400, task__collision_ends_episode=False)
    rng = np.random.default_rng(1)
    for seed in range(5):
        obs, info = env.reset(seed=seed)
        shortest, walked, terminated = info["shortest_path_m"], 0.0, False
        while True:
            before = obs["position"].copy()
            obs, _, terminated, truncated, info = env.step(int(rng.integers(0, 3)))
            walked += float(np.linalg.norm(obs["position"] - before))
            if terminated or truncated:
                break
        if terminated:
            assert walked >= shortest - 1e-6


def test_extended_actions_move_sideways_and_back():
    env = hernav.Env(SMALL_ROOM, TINY, sim__actions="extended", task__collision_ends_episode=False)
    assert env.action_space.n == 6
    for seed in range(20):
        obs, _ = env.reset(seed=seed)
        start = obs["position"].copy()
        obs, _, _, _, ahead = env.step(AHEAD)
        if ahead["collision"]:
            continue
        obs, _, _, _, back = env.step(3)  # back where it started: the way it came is free
        assert not back["collision"] and np.array_equal(obs["position"], start)
        obs, _, _, _, left = env.step(4)  # sideways: one cell across the heading, or blocked
        moved = np.abs(obs["position"] - start)
        assert left["collision"] or np.isclose(moved.max(), 0.18) and moved.min() == 0.0
        return
    pytest.fail("no start in 20 seeds could move ahead")


def test_goal_env_compute_reward_scores_relabelled_goals_like_the_env():
    env = hernav.GoalEnv(SMALL_ROOM, TINY, task__collision_ends_episode=False, task__max_steps=1000)
    obs, _ = env.reset(seed=6)
    infos, achieved, desired, rewards = [], [], [], []
    rng = np.random.default_rng(2)
    for _ in range(60):
        obs, reward, terminated, truncated, info = env.step(int(rng.integers(0, 3)))
        infos.append(info), achieved.append(obs["achieved_goal"]), desired.append(obs["desired_goal"])
        rewards.append(reward)
        assert env.compute_reward(obs["achieved_goal"], obs["desired_goal"], info) == reward
        if terminated or truncated:
            break
    batch = env.compute_reward(np.array(achieved), np.array(desired), np.array(infos))
    assert np.array_equal(batch, np.array(rewards))
    # Relabelled to where the agent ended up, the last step succeeds (reward 0) unless it collided.
    last = env.compute_reward(achieved[-1], achieved[-1], infos[-1])
    assert last == (-1.0 if infos[-1]["collision"] else 0.0)


def test_sparse_reward_follows_equation_3_3():
    env = hernav.GoalEnv(SMALL_ROOM, TINY, task__reward__kind="sparse", task__collision_ends_episode=False)
    obs, _ = env.reset(seed=7)
    _, reward, _, _, info = env.step(LEFT)
    assert reward == (0.0 if info["success"] else -1.0)
    far = obs["achieved_goal"] + np.float32(10.0)
    assert env.compute_reward(far, obs["achieved_goal"], info) == -1.0


def test_zero_copy_frames_are_read_only_views_of_the_pose_cache():
    env = hernav.Env(SMALL_ROOM, TINY, zero_copy=True)
    obs, _ = env.reset(seed=8)
    assert not obs["rgb"].flags.writeable
    again, _ = env.reset(seed=8)
    assert np.shares_memory(obs["rgb"], again["rgb"])
    copied, _ = hernav.Env(SMALL_ROOM, TINY).reset(seed=8)
    assert copied["rgb"].flags.writeable and np.array_equal(copied["rgb"], obs["rgb"])


def test_live_rendering_shows_what_the_pose_cache_shows():
    cached, live = hernav.Env(SMALL_ROOM, TINY), hernav.Env(SMALL_ROOM, TINY, sim__pose_cache=False)
    a, _ = rollout(cached, 9, [0, 1, 0, 2, 0, 0])
    b, _ = rollout(live, 9, [0, 1, 0, 2, 0, 0])
    assert np.array_equal(a, b)


def test_depth_is_metres_along_the_view_axis():
    env = hernav.Env(SMALL_ROOM, TINY, depth=True)
    obs, _ = env.reset(seed=10)
    depth = obs["depth"]
    assert depth.shape == (32, 32) and depth.dtype == np.float32
    assert 0.05 <= depth.min() and depth.max() <= hernav._hernav.depth_far_m
    # The bottom row sees the floor 0.9 m below the camera, along rays (1 - 1/32) tan 45 deg down
    # from the view axis (fov 90 deg): depth 0.9 / (1 - 1/32), where nothing stands nearer.
    assert np.median(depth[-1]) == pytest.approx(0.9 / (1 - 1 / 32), abs=2e-3)


def test_held_out_goals_are_asked_for_by_name_and_never_drawn_for_training():
    env = hernav.Env("living_room")
    inner = env.unwrapped._env

    def goal_cells(goals, n=600):
        cells = set()
        for seed in range(n):
            env.reset(seed=seed, options={"goals": goals})
            cells.add(inner.goal_cell)
        return cells

    train, validation, any_goal = goal_cells("train"), goal_cells("validation"), goal_cells("any")
    assert train and validation and not train & validation
    assert any_goal & train and any_goal & validation
    with pytest.raises(hernav.HernavError, match="goals: expected train, validation or any"):
        env.reset(seed=1, options={"goals": "test"})


def test_the_info_says_success_under_both_names_and_the_room():
    env = hernav.Env(SMALL_ROOM, TINY, task__max_steps=1000)
    _, info = env.reset(seed=3)
    assert info["success"] is False and info["is_success"] is False and info["scene"] == 0
    rng = np.random.default_rng(1)
    terminated = truncated = False
    while not (terminated or truncated):
        _, _, terminated, truncated, info = env.step(int(rng.integers(0, 3)))
        assert info["is_success"] == info["success"]
    vec = hernav.VectorEnv(2, SMALL_ROOM, TINY)
    vec.reset(seed=1)
    _, _, _, _, infos = vec.step(np.array([0, 0]))
    assert np.array_equal(infos["is_success"], infos["success"])
