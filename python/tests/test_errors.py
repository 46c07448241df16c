"""Bad input from Python raises hernav.HernavError with the command line's own one-line message,
and never takes the interpreter down."""
import numpy as np
import pytest

import hernav
from conftest import SMALL_ROOM, TINY, run_cli


def cli_error(*args):
    """The one line `hernav` prints for bad input, without its 'hernav: error: ' prefix."""
    result = run_cli(*args, check=False)
    assert result.returncode != 0
    line = result.stderr.strip().splitlines()[-1]
    assert line.startswith("hernav: error: ")
    return line[len("hernav: error: "):]


def python_error(make):
    with pytest.raises(hernav.HernavError) as caught:
        make()
    message = str(caught.value)
    assert "\n" not in message
    return message


@pytest.mark.parametrize("key, value", [("bogus.key", "1"), ("task.max_steps", "many"), ("sim.grid_size", "-3"),
                                        ("sim.actions", "sideways"), ("task.reward.kind", "dense")])
def test_config_errors_carry_the_command_lines_message(key, value):
    expected = cli_error("config", "show", "--set", f"{key}={value}")
    assert python_error(lambda: hernav.Env("living_room", overrides={key: value})) == expected
    assert python_error(lambda: hernav.VectorEnv(2, "living_room", overrides={key: value})) == expected


def test_a_missing_config_or_scene_file_carries_the_command_lines_message():
    assert python_error(lambda: hernav.Env(config="/nowhere/hernav.yaml")) == cli_error("config", "show", "/nowhere/hernav.yaml")
    expected = cli_error("eval", "--set", "sim.scenes=[/nowhere/scene.yaml]", "--run-dir", "/nowhere/run")
    assert python_error(lambda: hernav.Env("/nowhere/scene.yaml")) == expected


def test_unknown_rooms_name_what_exists():
    assert "living_room" in python_error(lambda: hernav.Env("castle"))
    assert "kitchen" in python_error(lambda: hernav.Env({"category": "castle", "seed": 1}))
    assert "seed" in python_error(lambda: hernav.Env({"category": "kitchen", "seed": -1}))


@pytest.mark.parametrize("action", [3, -1, 1.5, "ahead", [0, 1], None])
def test_an_action_out_of_range_or_of_the_wrong_type_is_an_error(action):
    env = hernav.Env(SMALL_ROOM, TINY)
    env.reset(seed=1)
    assert "action" in python_error(lambda: env.step(action))
    env.step(0)  # the env still works


def test_stepping_after_the_end_or_before_a_reset_is_an_error():
    env = hernav.Env(SMALL_ROOM, TINY, task__max_steps=1)
    assert "reset" in python_error(lambda: env.step(0))
    env.reset(seed=1)
    _, _, terminated, truncated, _ = env.step(1)
    assert terminated or truncated
    assert python_error(lambda: env.step(1)) == "step: the episode is over; call reset first"


def test_bad_reset_options_and_vector_actions_are_errors():
    env = hernav.Env(SMALL_ROOM, TINY)
    assert "unknown option" in python_error(lambda: env.reset(options={"start": 3}))
    assert "not on the grid" in python_error(lambda: env.reset(options={"start_pose": 10**6, "goal_cell": 0}))
    vec = hernav.VectorEnv(3, SMALL_ROOM, TINY)
    vec.reset(seed=1)
    assert "expected 3 actions" in python_error(lambda: vec.step(np.zeros(2, np.int64)))
    assert "out of range" in python_error(lambda: vec.step(np.array([0, 9, 0])))
    assert "integers" in python_error(lambda: vec.step(np.array([0.5, 1, 0])))
    vec.step(np.array([0, 1, 2]))  # nothing was stepped by the bad calls, and it still works


def test_run_folders_that_are_not_runs_are_errors(tmp_path):
    assert "not a run folder" in python_error(lambda: hernav.load_agent(tmp_path))
    assert "not a run folder" in python_error(lambda: hernav.Encoder(tmp_path))
    assert "not a run folder" in python_error(lambda: hernav.Env(SMALL_ROOM, TINY, latents_from=tmp_path))


def test_a_damaged_agent_checkpoint_is_an_error(tiny_run, tmp_path):
    run, _ = tiny_run
    damaged = tmp_path / "agent.ckpt"
    data = open(f"{run}/agent_latest.ckpt", "rb").read()
    damaged.write_bytes(data[: len(data) // 2])
    assert "agent.ckpt" in python_error(lambda: hernav.load_agent(run, checkpoint=damaged))


def test_compute_reward_without_the_steps_info_says_what_it_needs():
    env = hernav.GoalEnv(SMALL_ROOM, TINY)
    obs, _ = env.reset(seed=1)
    message = python_error(lambda: env.compute_reward(obs["achieved_goal"][None], obs["desired_goal"][None], [{}]))
    assert "copy_info_dict=True" in message


def test_a_closed_env_refuses_to_step_or_reset():
    env = hernav.Env(SMALL_ROOM, TINY)
    env.reset(seed=1)
    env.close()
    assert python_error(lambda: env.step(0)) == "step: the environment is closed"
    assert python_error(lambda: env.reset(seed=1)) == "reset: the environment is closed"
    vec = hernav.VectorEnv(2, SMALL_ROOM, TINY)
    vec.reset(seed=1)
    vec.close()
    assert python_error(lambda: vec.step(np.array([0, 1]))) == "step: the environment is closed"


@pytest.mark.parametrize("seed", [2**64, -1, 1.5, "7", True])
def test_a_seed_that_is_no_64_bit_integer_is_our_error(seed):
    env = hernav.Env(SMALL_ROOM, TINY)
    assert "seed" in python_error(lambda: env.reset(seed=seed))
    env.reset(seed=2**64 - 1)  # the largest seed works
    vec = hernav.VectorEnv(3, SMALL_ROOM, TINY)
    assert "seed" in python_error(lambda: vec.reset(seed=2**64 - 2))  # env 2 would get 2**64
    vec.reset(seed=2**64 - 3)
