"""Config keys from Python: the same dotted keys as `--set`, given as a dict or as keyword
arguments with `__` for the dots (task__max_steps=100 is task.max_steps=100)."""
import json
import os

from ._hernav import HernavError


def override_list(overrides=None, keywords=None, scene=None):
    """`--set` strings for the C++ config reader, which reports unknown keys and bad values."""
    items = dict(overrides or {})
    for key, value in (keywords or {}).items():
        items[key.replace("__", ".")] = value
    out = []
    for key, value in items.items():
        if not isinstance(key, str) or not key:
            raise HernavError(f"config: keys are dotted strings such as 'task.max_steps', got {key!r}")
        if isinstance(value, os.PathLike):
            value = os.fspath(value)
        out.append(f"{key}={value if isinstance(value, str) else json.dumps(value)}")
    if scene is not None:
        out.append("sim.scenes=" + json.dumps([scene]))
    return out


def config_path(config):
    """The config file for the C++ reader: "" means the bundled default."""
    return "" if config is None else os.fspath(config)
