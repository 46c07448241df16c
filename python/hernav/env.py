"""hernav.Env: one room and the navigation task of the thesis as a gymnasium.Env."""
import os

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from . import _hernav
from .scenes import resolve_scene
from .settings import config_path, override_list

_MARGIN = 1.0  # metres around the reachable cells in which positions and goals are declared to lie


class Env(gym.Env):
    """The navigation task: from a random start cell and heading, reach a random goal cell.

    scene: a bundled room's name ("living_room", ...), a scene.yaml or its folder, or a generated
        room {"category": "kitchen", "seed": 3}; None keeps the config's sim.scenes.
    config: a hernav YAML config (None: the bundled default, configs/default.yaml).
    overrides / keyword arguments: config keys as for `--set` ({"task.max_steps": 100}, or
        task__max_steps=100). Rewards and ends follow the config's task section, actions sim.actions.
    depth: also observe a depth image (metres).
    latents_from: a run folder; observations then carry its frozen encoder's code of the frame
        ("latent") instead of the pixels ("rgb"), then the depth strip of the run's agent when it
        sees one (rl.depth_strip; make the env with depth=True). standardize_latents scales each
        dimension to zero mean and unit variance over the env's poses. agent_codes=True instead
        gives the codes as the run's trained agent sees them: its checkpoint's own transform
        (standardised over its training poses, rl.train.latent_components), in any rooms, so that
        a peer learns from the agent's own inputs.

    Observations are a Dict of "rgb" (H x W x 3 uint8; with zero_copy=True a read-only view into
    the pose cache instead of a copy, when sim.pose_cache is on) or "latent", optionally "depth",
    "position" and "goal" (x, z in metres, float64: the values the rewards are computed from) and
    "previous_action". Reaching the goal and a collision under the thesis's rule terminate;
    task.max_steps truncates. The info of each step carries "success" (and, under the name SB3's
    callbacks and Monitor read, "is_success"), "collision", "distance", "pose", "scene",
    "shortest_path_m" and "steps".
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scene=None, config=None, overrides=None, *, depth=False, latents_from=None,
                 standardize_latents=False, agent_codes=False, zero_copy=False, render_mode=None, **settings):
        if depth:
            settings["sim__camera__depth"] = True
        sets = override_list(overrides, settings, resolve_scene(scene))
        self._task = make_task(config, sets, latents_from, standardize_latents, agent_codes)
        self._start(render_mode, zero_copy)

    @classmethod
    def sharing(cls, other, *, render_mode=None):
        """Another env of `other`'s task (its rooms, renderer, pose cache and codes, nothing loaded
        or encoded again) with its own stream of episodes: many envs for one price (SB3's
        DummyVecEnv), each seeded on its own."""
        env = cls.__new__(cls)
        env._task = other._task
        env._start(render_mode, other._zero_copy)
        return env

    def _start(self, render_mode, zero_copy):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise _hernav.HernavError(f"render_mode: expected 'rgb_array' or None, got {render_mode!r}")
        self._env = _hernav.TaskEnv(self._task)
        self.render_mode = render_mode
        self._zero_copy = bool(zero_copy)
        self.action_space = spaces.Discrete(self._task.action_count)
        self.observation_space = spaces.Dict(self._observation_spaces())
        self._seeded = False
        self._closed = False

    # --- spaces -------------------------------------------------------------------------
    def _observation_spaces(self):
        return observation_spaces(self._task)

    # --- observations -----------------------------------------------------------------------
    def _image(self):
        return self._env.latent() if self._task.has_latents else self._env.rgb(self._zero_copy)

    def _observation(self):
        e = self._env
        name = "latent" if self._task.has_latents else "rgb"
        out = {name: self._image()}
        if self._task.depth:
            out["depth"] = e.depth()
        out["position"] = np.asarray(e.position, dtype=np.float64)
        out["goal"] = np.asarray(e.goal, dtype=np.float64)
        out["previous_action"] = e.previous_action
        return out

    def _info(self, outcome=None):
        e = self._env
        x, z = e.position
        success = bool(outcome.reached) if outcome else False
        return {
            "success": success,
            "is_success": success,
            "collision": bool(outcome.collided) if outcome else False,
            "distance": e.distance,
            "pose": np.array([x, z, e.heading], dtype=np.float64),
            "scene": e.scene,
            "shortest_path_m": e.shortest_path_m,
            "steps": e.steps,
        }

    # --- the Gymnasium API ------------------------------------------------------------------
    def reset(self, *, seed=None, options=None):
        self._check_open("reset")
        seed = check_seed(seed)
        super().reset(seed=seed)
        # Unseeded first resets draw from Gymnasium's own (randomly seeded) generator.
        if seed is None and not self._seeded:
            seed = int(self.np_random.integers(0, 2**63 - 1))
        self._seeded = True
        options = dict(options or {})
        start, goal = options.pop("start_pose", -1), options.pop("goal_cell", -1)
        scene = options.pop("scene", -1)
        # An episodes file's episode names its previous action too (its "hernav" fields).
        previous_action = options.pop("previous_action", -1)
        # Which goals a drawn episode asks for: "train", "validation" (the held-out goal blocks,
        # task.goal_split) or "any".
        goals = options.pop("goals", "train")
        if options:
            raise _hernav.HernavError(f"reset: unknown option(s) {', '.join(map(str, options))} "
                                      "(known: start_pose, goal_cell, scene, previous_action, goals)")
        self._env.reset(seed, scene, start, goal, goals, previous_action)
        return self._observation(), self._info()

    def step(self, action):
        self._check_open("step")
        outcome = self._env.step(_action_index(action))
        return self._observation(), outcome.reward, outcome.terminated, outcome.truncated, self._info(outcome)

    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() without render_mode; make the env with render_mode='rgb_array'")
            return None
        return np.array(self._env.rgb())

    def close(self):
        self._closed = True

    def _check_open(self, what):
        if self._closed:
            raise _hernav.HernavError(f"{what}: the environment is closed")

    # --- for users and wrappers -----------------------------------------------------------
    def fill_pose_cache(self):
        """Renders every pose now rather than on first sight (with sim.pose_cache, the default)."""
        self._task.fill_pose_cache()

    @property
    def resolved_config(self):
        """The whole config the env runs with, as YAML (what config.resolved.yaml would hold)."""
        return self._task.resolved_config


def make_task(config, sets, latents_from, standardize_latents, agent_codes=False):
    """The C++ task of an env (or of all of a vector env's envs)."""
    if agent_codes and standardize_latents:
        raise _hernav.HernavError("give standardize_latents or agent_codes, not both (the agent's codes are "
                                  "standardised its own way)")
    if agent_codes and latents_from is None:
        raise _hernav.HernavError("agent_codes: needs latents_from, a trained run folder")
    codes = "agent" if agent_codes else "standardized" if standardize_latents else "raw"
    return _hernav.Task(config_path(config), sets, os.fspath(latents_from) if latents_from is not None else "", codes)


def place_space(task):
    """Where positions and goals lie: the reachable cells' bounding box and a margin."""
    low = np.asarray(task.low, dtype=np.float64) - _MARGIN
    high = np.asarray(task.high, dtype=np.float64) + _MARGIN
    return spaces.Box(low, high, dtype=np.float64)


def image_space(task):
    """The frame's key and space: the code of every pose lies within its table's bounds."""
    if task.has_latents:
        low, high = np.array(task.latent_low, np.float32), np.array(task.latent_high, np.float32)
        return "latent", spaces.Box(low, high, dtype=np.float32)
    return "rgb", spaces.Box(0, 255, (task.height, task.width, 3), dtype=np.uint8)


def observation_spaces(task):
    """hernav.Env's observation keys and their spaces (hernav.VectorEnv's per env)."""
    name, space = image_space(task)
    out = {name: space}
    if task.depth:
        out["depth"] = spaces.Box(0.0, _hernav.depth_far_m, (task.height, task.width), dtype=np.float32)
    out["position"] = place_space(task)
    out["goal"] = place_space(task)
    out["previous_action"] = spaces.Discrete(task.action_count)
    return out


def check_seed(seed, count=1):
    """A seed as an int, checked: None, or an integer with seed + count - 1 within 64 bits."""
    if seed is None:
        return None
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
        raise _hernav.HernavError(f"reset: a seed is one integer, got {seed!r}")
    seed = int(seed)
    if not 0 <= seed <= 2**64 - count:
        raise _hernav.HernavError(f"reset: a seed lies in 0..{2**64 - count} (64 bits), got {seed}")
    return seed


def _action_index(action):
    """An int from whatever holds one action (int, NumPy scalar, 0-d or 1-element array)."""
    try:
        array = np.asarray(action)
        if array.size != 1 or not np.issubdtype(array.dtype, np.integer):
            raise TypeError
        return int(array.reshape(()))
    except (TypeError, ValueError):
        raise _hernav.HernavError(f"step: an action is one integer, got {action!r}") from None
