"""hernav.VectorEnv: N envs in one call behave exactly like N hernav.Env seeded seed + i, with
Gymnasium's next-step autoreset, in pixels and in latents."""
import numpy as np
import pytest

import hernav
from conftest import SMALL_ROOM, TINY


def lockstep(n, steps, seed, **kwargs):
    """Steps a VectorEnv and n single envs with the same actions; returns both records."""
    vec = hernav.VectorEnv(n, SMALL_ROOM, TINY, **kwargs)
    singles = [hernav.Env(SMALL_ROOM, TINY, **kwargs) for _ in range(n)]
    key = "latent" if "latents_from" in kwargs else "rgb"
    obs, _ = vec.reset(seed=seed)
    single_obs = [e.reset(seed=seed + i)[0] for i, e in enumerate(singles)]
    ended = [False] * n
    rng = np.random.default_rng(seed)
    for _ in range(steps):
        for i in range(n):
            assert np.array_equal(obs[key][i], single_obs[i][key])
            assert np.array_equal(obs["position"][i], single_obs[i]["position"])
            assert np.array_equal(obs["goal"][i], single_obs[i]["goal"])
            assert obs["previous_action"][i] == single_obs[i]["previous_action"]
        actions = rng.integers(0, 3, n)
        obs, rewards, terminated, truncated, info = vec.step(actions)
        for i, e in enumerate(singles):
            if ended[i]:  # next-step autoreset: this step started a new episode
                single_obs[i], _ = e.reset()
                assert rewards[i] == 0 and not terminated[i] and not truncated[i]
            else:
                single_obs[i], r, term, trunc, single_info = e.step(int(actions[i]))
                assert (rewards[i], terminated[i], truncated[i]) == (r, term, trunc)
                assert info["success"][i] == single_info["success"] and info["collision"][i] == single_info["collision"]
            ended[i] = bool(terminated[i] or truncated[i])
    return vec


def test_vector_env_matches_single_envs_with_autoreset():
    vec = lockstep(4, 80, seed=11)  # tiny.yaml ends episodes after 30 steps: several autoresets
    assert vec.observation_space["rgb"].shape == (4, 32, 32, 3)
    assert vec.single_observation_space.contains({k: v[0] for k, v in vec.reset(seed=1)[0].items()})


def test_vector_env_live_frames_match_single_envs():
    # Without the pose cache the vector env draws all its envs' frames before reading any back,
    # the later half on llvmpipe's second display (sim.render_threads).
    lockstep(5, 40, seed=12, sim__pose_cache=False)


def test_vector_env_with_latents_matches_single_envs(tiny_run):
    run, _ = tiny_run
    lockstep(3, 40, seed=12, latents_from=run, standardize_latents=True)


def test_latents_are_the_encoders_codes_of_the_frames(tiny_run):
    run, _ = tiny_run
    pixels = hernav.Env(SMALL_ROOM, TINY, task__collision_ends_episode=False)
    latents = hernav.Env(SMALL_ROOM, TINY, task__collision_ends_episode=False, latents_from=run)
    encoder = hernav.Encoder(run)
    a, _ = pixels.reset(seed=13)
    b, _ = latents.reset(seed=13)
    for action in [0, 0, 1, 0, 0, 2, 2, 0, 0, 0]:
        np.testing.assert_allclose(encoder(a["rgb"]), b["latent"], rtol=1e-5, atol=1e-5)
        a, *_ = pixels.step(action)
        b, *_ = latents.step(action)
    assert encoder(np.stack([a["rgb"], a["rgb"]])).shape == (2, encoder.latent_size)


def test_standardized_latents_have_zero_mean_and_unit_variance_over_the_poses(tiny_run):
    run, _ = tiny_run
    vec = hernav.VectorEnv(64, SMALL_ROOM, TINY, latents_from=run, standardize_latents=True)
    codes = [vec.reset(seed=s)[0]["latent"] for s in range(0, 640, 64)]
    codes = np.concatenate(codes)
    assert np.all(np.abs(codes.mean(0)) < 0.5) and np.all(np.abs(codes.std(0) - 1) < 0.5)


def test_copy_false_hands_back_the_same_arrays():
    vec = hernav.VectorEnv(2, SMALL_ROOM, TINY, copy=False)
    a, _ = vec.reset(seed=1)
    b, *_ = vec.step(np.array([1, 1]))
    assert a["rgb"] is b["rgb"]
    copied = hernav.VectorEnv(2, SMALL_ROOM, TINY)
    c, _ = copied.reset(seed=1)
    d, *_ = copied.step(np.array([1, 1]))
    assert c["rgb"] is not d["rgb"] and not np.shares_memory(c["rgb"], d["rgb"])
