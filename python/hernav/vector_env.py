"""hernav.VectorEnv: N copies of the task stepped in one C++ call with the GIL released
(Gymnasium's vector API). They share the loaded scenes, one renderer with its pose cache, and,
with latents_from, the code of every pose, so a step with latents is a table look-up."""
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv as _GymVectorEnv
from gymnasium.vector.utils import batch_space

from . import _hernav
from .env import check_seed, make_task, observation_spaces
from .scenes import resolve_scene
from .settings import override_list


class VectorEnv(_GymVectorEnv):
    """num_envs environments of hernav.Env's task; the arguments are hernav.Env's. An env whose
    episode ended starts a new one on its next step (autoreset "next step": that step's action
    is unused, its reward 0). copy=False hands back the same arrays at every step, overwritten in
    place (fastest; copy what you keep)."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, num_envs, scene=None, config=None, overrides=None, *, depth=False, latents_from=None,
                 standardize_latents=False, agent_codes=False, copy=True, **settings):
        if depth:
            settings["sim__camera__depth"] = True
        sets = override_list(overrides, settings, resolve_scene(scene))
        self._task = make_task(config, sets, latents_from, standardize_latents, agent_codes)
        self._batch = _hernav.BatchEnv(self._task, int(num_envs))
        self.num_envs = int(num_envs)
        self._copy = copy
        self.single_observation_space = spaces.Dict(observation_spaces(self._task))
        self.single_action_space = spaces.Discrete(self._task.action_count)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._outputs, self._arrays = self._make_outputs()

    def _make_outputs(self):
        n, t = self.num_envs, self._task
        arrays = {}
        if t.has_latents:
            arrays["latent"] = np.zeros((n, t.latent_size), np.float32)
        else:
            arrays["rgb"] = np.zeros((n, t.height, t.width, 3), np.uint8)
        if t.depth:
            arrays["depth"] = np.zeros((n, t.height, t.width), np.float32)
        arrays["position"] = np.zeros((n, 2), np.float64)
        arrays["goal"] = np.zeros((n, 2), np.float64)
        arrays["previous_action"] = np.zeros(n, np.int64)
        for name, dtype in (("reward", np.float64), ("distance", np.float64), ("shortest_path_m", np.float64),
                            ("terminated", bool), ("truncated", bool), ("success", bool), ("collision", bool),
                            ("reset", bool)):
            arrays[name] = np.zeros(n, dtype)
        outputs = _hernav.BatchOutputs()
        for name, array in arrays.items():
            setattr(outputs, name, array)
        return outputs, arrays

    _OBSERVATION_KEYS = ("rgb", "latent", "depth", "position", "goal", "previous_action")

    def _take(self, name):
        """An output array: a copy, or with copy=False the array itself."""
        return self._arrays[name].copy() if self._copy else self._arrays[name]

    def _results(self):
        observation = {k: self._take(k) for k in self._OBSERVATION_KEYS if k in self._arrays}
        info = {k: self._take(k) for k in ("success", "collision", "distance", "shortest_path_m")}
        info["is_success"] = self._take("success")  # the name SB3's callbacks read
        info.update({"_" + k: np.ones(self.num_envs, bool) for k in list(info)})
        return observation, info

    def reset(self, *, seed=None, options=None):
        self._check_open("reset")
        if options:
            raise _hernav.HernavError("reset: VectorEnv takes no options")
        if seed is not None and not isinstance(seed, (int, np.integer)):
            raise _hernav.HernavError("reset: VectorEnv takes one integer seed (env i gets seed + i)")
        seed = check_seed(seed, self.num_envs)
        if seed is None and not getattr(self, "_seeded", False):
            seed = int(np.random.default_rng().integers(0, 2**62))
        self._seeded = True
        self._batch.reset(seed, self._outputs)
        return self._results()

    def step(self, actions):
        self._check_open("step")
        actions = np.asarray(actions)
        if not np.issubdtype(actions.dtype, np.integer):
            raise _hernav.HernavError(f"step: actions are integers, got an array of {actions.dtype}")
        actions = np.ascontiguousarray(actions.reshape(-1), dtype=np.int64)
        self._batch.step(actions, self._outputs)
        observation, info = self._results()
        return observation, self._take("reward"), self._take("terminated"), self._take("truncated"), info

    def fill_pose_cache(self):
        """Renders every pose now rather than on first sight (with sim.pose_cache, the default)."""
        self._task.fill_pose_cache()

    def close_extras(self, **kwargs):
        self._closed = True

    def _check_open(self, what):
        if getattr(self, "_closed", False):
            raise _hernav.HernavError(f"{what}: the environment is closed")
