"""The tests that need Stable-Baselines3 and PyTorch (marked sb3; `make test-sb3` runs them in an
environment of their own, python/requirements-sb3.txt): SB3's environment checker beside
Gymnasium's on every registered id and on the latent and depth variants, the SB3 example, and
PyTorch's compiler loading after Mesa."""
import os
import subprocess
import sys
import warnings

import gymnasium as gym
import pytest
from gymnasium.utils.env_checker import check_env as gymnasium_check_env

import hernav
from conftest import TINY, SMALL_ROOM

pytestmark = pytest.mark.sb3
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


@pytest.mark.parametrize("env_id", hernav.ENV_IDS)
def test_registered_ids_pass_both_checkers(env_id):
    env = gym.make(env_id, render_mode="rgb_array")
    check_both(env.unwrapped)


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
    check_both(env.unwrapped)


def test_the_sb3_example_runs(tiny_run):
    """python/examples/sb3_her.py, shortened to a few hundred steps on the tiny run's encoder."""
    run, _ = tiny_run
    example = os.path.join(os.path.dirname(__file__), "..", "examples", "sb3_her.py")
    out = subprocess.run([sys.executable, example, run, "400"], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "greedy success:" in out.stdout and "of 100 episodes" in out.stdout


def test_pytorchs_compiler_loads_after_a_frame_was_rendered():
    """triton (torch._dynamo, which SB3's optimisers import) crashed loading after Mesa's LLVM."""
    code = "import hernav; e = hernav.Env('living_room'); e.reset(seed=1); import torch._dynamo; print('ok')"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr[-1000:]
