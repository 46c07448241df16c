"""hernav for Python: hernav's rooms and task as Gymnasium environments, and a run's trained
encoder and agent (docs/python.md).

    import gymnasium as gym, hernav
    env = gym.make("hernav/LivingRoom-v0")
    obs, info = env.reset(seed=1)
"""
import os as _os

# An installed wheel carries the bundled configs and scenes; a build tree finds them in the source.
_data = _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), "data")
if _os.path.isdir(_data) and not _os.environ.get("HERNAV_DATA_DIR"):
    _os.environ["HERNAV_DATA_DIR"] = _data


def _load_triton_first():
    """PyTorch's triton (which SB3's optimisers import through torch._dynamo) segfaults when its
    libtriton loads after Mesa's llvmpipe has loaded LLVM, as the first rendered frame does; the
    other way round both work. So where triton is installed, its library is loaded now."""
    import importlib.util

    try:
        if importlib.util.find_spec("triton") is not None:
            import triton._C.libtriton  # noqa: F401
    except Exception:  # a broken triton is PyTorch's concern, not a reason to fail here
        pass


_load_triton_first()

from ._hernav import HernavError  # noqa: E402
from .env import Env  # noqa: E402
from .goal_env import GoalEnv  # noqa: E402
from .vector_env import VectorEnv  # noqa: E402
from .trained import Agent, Encoder, load_agent  # noqa: E402
from .scenes import bundled_scenes, generated_room  # noqa: E402
from .registration import ENV_IDS, register_envs  # noqa: E402

register_envs()

__all__ = [
    "Agent", "ENV_IDS", "Encoder", "Env", "GoalEnv", "HernavError", "VectorEnv",
    "bundled_scenes", "generated_room", "load_agent", "register_envs",
]
