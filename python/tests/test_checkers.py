"""Gymnasium's and Stable-Baselines3's own environment checkers, on every registered id and on
both variants with latents and depth; a warning from either fails the test."""
import warnings

import gymnasium as gym
import pytest
from gymnasium.utils.env_checker import check_env as gymnasium_check_env

import hernav
from conftest import TINY, SMALL_ROOM

sb3_checker = pytest.importorskip("stable_baselines3.common.env_checker")


# The one warning we accept, and why: SB3's default policies take uint8 images or flat vectors,
# and depth is a float image in metres (a user gives SB3 a feature extractor for it).
DEPTH_IS_A_FLOAT_IMAGE = "Your observation depth has an unconventional shape"


def check_both(env, explained=()):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        gymnasium_check_env(env)
        sb3_checker.check_env(env, warn=True)
    unexplained = [str(w.message) for w in caught if not any(e in str(w.message) for e in explained)]
    assert not unexplained
    return [str(w.message) for w in caught]


def test_every_bundled_room_is_registered_in_both_variants():
    assert len(hernav.ENV_IDS) == 2 * len(hernav.bundled_scenes())
    assert "hernav/LivingRoom-v0" in hernav.ENV_IDS and "hernav/LivingRoomGoal-v0" in hernav.ENV_IDS


@pytest.mark.parametrize("env_id", hernav.ENV_IDS)
def test_registered_ids_pass_both_checkers(env_id):
    env = gym.make(env_id, render_mode="rgb_array")
    check_both(env.unwrapped)
    env.reset(seed=3)
    assert env.render().shape == (64, 64, 3)


@pytest.mark.parametrize("env_id", ["hernav/LivingRoom-v0", "hernav/LivingRoomGoal-v0"])
def test_latent_and_depth_observations_pass_both_checkers(env_id, tiny_run):
    run, _ = tiny_run
    for options in ({"latents_from": run, "standardize_latents": True}, {"latents_from": run},
                    # SB3's CNN wants 36 x 36 or more; the test room's config renders 32 x 32.
                    {"depth": True, "sim__camera__width": 64, "sim__camera__height": 64}):
        env = gym.make(env_id, scene=SMALL_ROOM, config=TINY, render_mode="rgb_array", **options)
        depth = "depth" in options and env_id.endswith("LivingRoom-v0")
        seen = check_both(env.unwrapped, explained=[DEPTH_IS_A_FLOAT_IMAGE] if depth else [])
        assert any(DEPTH_IS_A_FLOAT_IMAGE in w for w in seen) == depth


def test_extended_actions_and_a_generated_room_pass_both_checkers():
    env = gym.make("hernav/Kitchen-v0", scene={"category": "kitchen", "seed": 2}, sim__actions="extended")
    assert env.action_space.n == 6
    check_both(env.unwrapped)
