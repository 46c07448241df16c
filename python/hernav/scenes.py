"""Which scene an environment loads: a bundled room by name, a scene.yaml (or its folder), or a
room of the generator by category and seed (written once into a cache folder)."""
import os
import tempfile

from . import _hernav
from ._hernav import HernavError


def bundled_scenes():
    """The names of the bundled rooms (scenes/<name>/scene.yaml)."""
    root = os.path.join(_hernav.data_dir(), "scenes")
    return sorted(n for n in os.listdir(root) if os.path.isfile(os.path.join(root, n, "scene.yaml")))


def _cache_dir():
    base = os.environ.get("HERNAV_CACHE_DIR") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "hernav")
    return os.path.join(base, "rooms")


def generated_room(category, seed=1):
    """The scene.yaml of the generator's room of `category` for `seed`, generated on first use.
    The same category and seed always give the same room (hernav gen-scenes)."""
    if category not in _hernav.categories():
        raise HernavError(f"scene: unknown room category '{category}' (one of {', '.join(_hernav.categories())})")
    if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
        raise HernavError(f"scene: the seed of a generated room must be a non-negative integer, got {seed!r}")
    folder = os.path.join(_cache_dir(), f"{category}-{seed}")
    scene = os.path.join(folder, "scene.yaml")
    if not os.path.isfile(scene):
        os.makedirs(_cache_dir(), exist_ok=True)
        # Written beside its final place and renamed, so a half-written room is never loaded.
        staging = tempfile.mkdtemp(prefix=f".{category}-{seed}.", dir=_cache_dir())
        _hernav.generate_room(category, seed, staging)
        try:
            os.rename(staging, folder)
        except OSError:
            if not os.path.isfile(scene):  # another process's room arrived first: use it
                raise
    return scene


def resolve_scene(scene):
    """An absolute scene.yaml path for the `scene` argument, or None to keep the config's scenes."""
    if scene is None:
        return None
    if isinstance(scene, dict):
        unknown = set(scene) - {"category", "seed"}
        if unknown or "category" not in scene:
            raise HernavError("scene: a generated room is given as {'category': ..., 'seed': ...}")
        return generated_room(scene["category"], scene.get("seed", 1))
    if not isinstance(scene, (str, os.PathLike)):
        raise HernavError(f"scene: expected a bundled room's name, a scene.yaml or a dict, got {type(scene).__name__}")
    scene = os.fspath(scene)
    bundled = os.path.join(_hernav.data_dir(), "scenes", scene, "scene.yaml")
    if os.sep not in scene and os.path.isfile(bundled):
        return bundled
    path = os.path.join(scene, "scene.yaml") if os.path.isdir(scene) else scene
    if not os.path.isfile(path) and os.sep not in scene and not scene.endswith((".yaml", ".yml")):
        raise HernavError(f"{scene}: no such bundled room (one of {', '.join(bundled_scenes())}); "
                          "else give a scene.yaml or its folder")
    return os.path.abspath(path)  # a missing file is reported by the scene reader, as on the command line
