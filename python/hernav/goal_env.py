"""hernav.GoalEnv: the same task in the goal-conditioned form HER libraries expect (SB3's
HerReplayBuffer, gymnasium-robotics): observation / achieved_goal / desired_goal, and a
vectorised compute_reward that scores a transition for any goal with the env's own reward."""
import numpy as np
from gymnasium import spaces

from ._hernav import HernavError
from .env import Env, image_space, place_space


class GoalEnv(Env):
    """Observations: "observation" (the frame, or its code with latents_from), "achieved_goal"
    (the agent's x, z) and "desired_goal" (the goal's x, z). The info of each step carries
    "previous_achieved_goal" and "collision", which compute_reward needs: the shaped reward
    (eq. 3.2) depends on the distance before the step as well as after it."""

    def _observation_spaces(self):
        _, image = image_space(self._task)
        return {"observation": image, "achieved_goal": place_space(self._task), "desired_goal": place_space(self._task)}

    def _observation(self):
        e = self._env
        return {
            "observation": self._image(),
            "achieved_goal": np.asarray(e.position, dtype=np.float64),
            "desired_goal": np.asarray(e.goal, dtype=np.float64),
        }

    def _info(self, outcome=None):
        info = super()._info(outcome)
        info["previous_achieved_goal"] = np.asarray(self._env.previous_position, dtype=np.float64)
        return info

    def compute_reward(self, achieved_goal, desired_goal, info):
        """The reward of reaching `achieved_goal` when `desired_goal` was asked for, for one
        transition (info a dict) or many (arrays of shape (..., 2) and an array or list of info
        dicts), exactly as the env scores its own steps."""
        achieved = np.asarray(achieved_goal, dtype=np.float64)
        desired = np.asarray(desired_goal, dtype=np.float64)
        single = isinstance(info, dict)
        infos = [info] if single else list(np.asarray(info, dtype=object).reshape(-1))
        if not all(isinstance(i, dict) and "previous_achieved_goal" in i and "collision" in i for i in infos):
            raise HernavError("compute_reward: needs each step's info (previous_achieved_goal, collision); "
                              "with SB3 give HerReplayBuffer copy_info_dict=True")
        previous = np.array([i["previous_achieved_goal"] for i in infos], dtype=np.float64).reshape(-1, 2)
        collided = np.array([bool(i["collision"]) for i in infos], dtype=bool)
        scenes = np.array([int(i.get("scene", 0)) for i in infos], dtype=np.int64)
        shape = achieved.shape[:-1]
        rewards = self._task.rewards(scenes, previous, achieved.reshape(-1, 2).copy(), desired.reshape(-1, 2).copy(),
                                     collided)
        return float(rewards[0]) if single and shape == () else rewards.reshape(shape)
