"""Gymnasium's own environment checker, on every registered id and on both variants with latents
and depth; a warning fails the test. Stable-Baselines3's checker runs on the same envs in
test_sb3.py (make test-sb3)."""
import warnings

import gymnasium as gym
import pytest
from gymnasium.utils.env_checker import check_env as gymnasium_check_env

import hernav
from conftest import TINY, SMALL_ROOM

# The one warning SB3's checker gives and we accept (test_sb3.py): depth is a float image in metres.
DEPTH_IS_A_FLOAT_IMAGE = "Your observation depth has an unconventional shape"


def check(env, explained=()):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        gymnasium_check_env(env)
    unexplained = [str(w.message) for w in caught if not any(e in str(w.message) for e in explained)]
    assert not unexplained
    return [str(w.message) for w in caught]


def test_every_bundled_room_is_registered_in_both_variants():
    assert len(hernav.ENV_IDS) == 2 * len(hernav.bundled_scenes())
    assert "hernav/LivingRoom-v0" in hernav.ENV_IDS and "hernav/LivingRoomGoal-v0" in hernav.ENV_IDS


@pytest.mark.parametrize("env_id", hernav.ENV_IDS)
def test_registered_ids_pass_the_checker(env_id):
    env = gym.make(env_id, render_mode="rgb_array")
    check(env.unwrapped)
    env.reset(seed=3)
    assert env.render().shape == (64, 64, 3)


@pytest.mark.parametrize("env_id", ["hernav/LivingRoom-v0", "hernav/LivingRoomGoal-v0"])
def test_latent_and_depth_observations_pass_the_checker(env_id, tiny_run):
    run, _ = tiny_run
    for options in ({"latents_from": run, "standardize_latents": True}, {"latents_from": run},
                    {"depth": True, "sim__camera__width": 64, "sim__camera__height": 64}):
        env = gym.make(env_id, scene=SMALL_ROOM, config=TINY, render_mode="rgb_array", **options)
        check(env.unwrapped)


def test_extended_actions_and_a_generated_room_pass_the_checker():
    env = gym.make("hernav/Kitchen-v0", scene={"category": "kitchen", "seed": 2}, sim__actions="extended")
    assert env.action_space.n == 6
    check(env.unwrapped)
