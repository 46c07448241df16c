"""A run folder's trained pieces from Python: its frozen encoder, and its agent acting greedily."""
import os

import numpy as np

from . import _hernav


class Encoder:
    """The run's frozen encoder (rl.train.encoder, else ae_best.ckpt): RGB frames to codes."""

    def __init__(self, run_dir):
        self._encoder = _hernav.Encoder(os.fspath(run_dir))

    @property
    def latent_size(self):
        return self._encoder.latent_size

    def __call__(self, frames):
        """Codes of frames: (H, W, 3) or (N, H, W, 3) uint8 in, (latent,) or (N, latent) float32 out."""
        frames = np.asarray(frames)
        if frames.dtype != np.uint8:
            raise _hernav.HernavError(f"encode: frames must be uint8 RGB, got {frames.dtype}")
        one = frames.ndim == 3
        codes = self._encoder.encode(np.ascontiguousarray(frames[None] if one else frames))
        return codes[0] if one else codes


class Agent:
    """The run's agent (agent_latest.ckpt, or `checkpoint`), greedy, on hernav.Env observations.
    Call reset() when the env resets; act() then carries the LSTM state through the episode. It
    acts on the observation's "rgb" (encoded here) or its raw "latent" (latents_from without
    standardize_latents: the agent applies its own scaling, as in training)."""

    def __init__(self, run_dir, checkpoint=None):
        run_dir = os.fspath(run_dir)
        self._policy = _hernav.Policy(run_dir, os.fspath(checkpoint) if checkpoint is not None else "")
        self._fresh = True

    @property
    def action_count(self):
        return self._policy.action_count

    def reset(self):
        """Starts an episode: the next act() begins from a zero LSTM state."""
        self._fresh = True

    @property
    def sees_heading(self):
        """Whether the agent takes the goal in its own frame (rl.goal_frame: agent), has the
        visit memory (rl.visit_memory) or the map's way (rl.map_way): act() then needs the heading,
        info["pose"][2] of hernav.Env."""
        return self._policy.sees_heading

    @property
    def sees_depth(self):
        """Whether the agent sees depth, a depth strip (rl.depth_strip) or the map's way
        (rl.map_way): act() then needs the observation's "depth" (hernav.Env(depth=True))."""
        return self._policy.sees_depth

    def act(self, observation, heading=None):
        """The greedy action for `observation` (a hernav.Env observation dict); `heading` (0..3,
        info["pose"][2]) for an agent that sees_heading."""
        if not isinstance(observation, dict) or "position" not in observation or "goal" not in observation:
            raise _hernav.HernavError("act: expected a hernav.Env observation (a dict with position and goal)")
        if heading is None and self.sees_heading:
            raise _hernav.HernavError("act: this agent needs its heading; pass heading=info['pose'][2]")
        heading = int(heading) if heading is not None else 0
        if self._fresh:
            self._policy.begin_episode(int(observation["previous_action"]))
            self._fresh = False
        position = tuple(float(v) for v in observation["position"])
        goal = tuple(float(v) for v in observation["goal"])
        depth = None
        if self.sees_depth:
            if "depth" not in observation:
                raise _hernav.HernavError("act: this agent sees depth; make the env with depth=True")
            depth = np.ascontiguousarray(observation["depth"], dtype=np.float32)
        if "rgb" in observation:
            rgb = np.ascontiguousarray(observation["rgb"], dtype=np.uint8)
            return self._policy.act_frame(rgb, position, goal, heading, depth)
        if "latent" in observation:
            latent = np.ascontiguousarray(observation["latent"], dtype=np.float32)
            return self._policy.act(latent, position, goal, heading, depth)
        raise _hernav.HernavError("act: the observation has neither rgb nor latent")

    @property
    def q_values(self):
        """The Q-values of the last act()."""
        return np.array(self._policy.q_values, dtype=np.float32)


def load_agent(run_dir, checkpoint=None):
    """The trained agent of a run folder (hernav train), ready to act greedily."""
    return Agent(run_dir, checkpoint)
