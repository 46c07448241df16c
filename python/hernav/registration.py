"""Gymnasium ids of the bundled rooms: hernav/<Room>-v0 (hernav.Env) and hernav/<Room>Goal-v0
(hernav.GoalEnv), each on the bundled default config."""
import gymnasium as gym

from .scenes import bundled_scenes


def _id_name(scene):
    return "".join(part.capitalize() for part in scene.split("_"))


ENV_IDS = []


def register_envs():
    """Registers every bundled room under both variants (done on `import hernav`)."""
    if ENV_IDS:
        return
    for scene in bundled_scenes():
        for suffix, entry in (("", "hernav.env:Env"), ("Goal", "hernav.goal_env:GoalEnv")):
            env_id = f"hernav/{_id_name(scene)}{suffix}-v0"
            if env_id not in gym.registry:
                gym.register(env_id, entry_point=entry, kwargs={"scene": scene})
            ENV_IDS.append(env_id)
