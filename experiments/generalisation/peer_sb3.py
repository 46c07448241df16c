#!/usr/bin/env python3
"""The generalisation study's peer: Stable-Baselines3's DQN + HER (HerReplayBuffer) and sb3-contrib's
RecurrentPPO on the final agent's own inputs, in its training rooms, for the CPU time it trained
in, then played on the validation rooms' episodes file as `hernav eval` plays it.

    build/venv-sb3/bin/python experiments/generalisation/peer_sb3.py --peer dqn_her \
        [--agent-run runs/generalisation-final/runs/final/hernav/seed-1] \
        [--episodes-file runs/generalisation-final/shared/episodes-validation-rooms.json] \
        [--seed 1] [--cpu-seconds S] [--out runs/generalisation-peer]

Inputs (what the final agent sees, computed by hernav in the same process): the frozen encoder's
code through the agent's own checkpoint transform (standardised over its training poses, its 64
principal components) and its 8 x 4 depth strip (hernav.GoalEnv / Env with agent_codes=True), the
goal in the agent's frame (distance, sine and cosine of the bearing, sine and cosine of the
heading; computed in the policy's feature extractor from position, goal and heading, so that HER's
relabelled goals get their own bearing), and for RecurrentPPO the previous action. Rooms and
rules: the agent run's config (300 generated rooms, shaped reward, a collision costs -1 and does
not end a training episode). Budget: the final agent's training seconds (one thread, evaluations
and encoding included there) as CPU seconds of this process on one PyTorch thread, the peer's
evaluations and set-up left out. Results: <out>/<peer>-s<seed>/{episodes.csv, result.json}, and
the trained policy's weights, policy.pt. `--play NAME=FILE` plays more episodes files after
training; with `--trained` it loads policy.pt instead of training (a sealed test played once, after
the peer was trained): episodes-NAME.csv and play-NAME.json beside the others.
"""
import argparse
import csv
import json
import math
import os
import sys
import time

import gymnasium as gym
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
AGENT_RUN = "runs/generalisation-final/runs/final/hernav/seed-1"
EPISODES_FILE = "runs/generalisation-final/shared/episodes-validation-rooms.json"

# The thesis's values where the algorithm has the same knob, the sb3-comparison study's tuning
# (DQN's step size 3e-4), SB3's defaults elsewhere; exploration scaled to a run of about the final
# agent's 400,000 steps (epsilon to 0.01 over its first fifth).
PEERS = {
    "dqn_her": dict(learning_rate=3e-4, buffer_size=200_000, learning_starts=2_000, batch_size=32, gamma=0.98,
                    train_freq=1, gradient_steps=1, target_update_interval=1_000, exploration_fraction=0.2,
                    exploration_final_eps=0.01, net_arch=[256, 256], n_sampled_goal=4, planned_steps=400_000),
    "recurrent_ppo": dict(n_envs=8, n_steps=128, batch_size=256, n_epochs=4, learning_rate=3e-4, gamma=0.98,
                          gae_lambda=0.95, ent_coef=0.01, lstm_hidden_size=128, net_arch=[256]),
}


class Heading(gym.ObservationWrapper):
    """Adds the sine and cosine of the agent's heading (yaw = heading quarter turns, as
    task::write_observation has it): to "observation" for the goal env (so HER's relabelling leaves
    it alone), as its own key "heading" otherwise; and, when the agent run has the map's way
    (rl.map_way), its five numbers as the key "way" (hernav's own map of this episode's depth
    images). The way depends on the goal, so the goal env, whose goals HER relabels, refuses it."""

    def __init__(self, env):
        super().__init__(env)
        spaces = dict(env.observation_space.spaces)
        self.goal_env = "observation" in spaces
        self.way = bool(env.unwrapped._task.has_way)
        if self.way and self.goal_env:
            raise SystemExit("peer_sb3: the map's way depends on the goal, which HER relabels; use recurrent_ppo")
        if self.way:
            spaces["way"] = gym.spaces.Box(0.0, 1.0, (5,), dtype=np.float32)
        if self.goal_env:
            box = spaces["observation"]
            spaces["observation"] = gym.spaces.Box(np.append(box.low, [-1, -1]).astype(np.float32),
                                                   np.append(box.high, [1, 1]).astype(np.float32), dtype=np.float32)
        else:
            spaces["heading"] = gym.spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
        self.observation_space = gym.spaces.Dict(spaces)

    def observation(self, obs):
        yaw = (int(self.env.unwrapped._env.heading) & 3) * (math.pi / 2)
        sc = np.array([math.sin(yaw), math.cos(yaw)], np.float32)
        obs = dict(obs)
        if self.goal_env:
            obs["observation"] = np.concatenate([obs["observation"], sc]).astype(np.float32)
        else:
            obs["heading"] = sc
        if self.way:
            obs["way"] = np.asarray(self.env.unwrapped._env.way(), np.float32)
        return obs


def agent_frame_extractor():
    """A features extractor that gives the network the final agent's inputs: the code and strip,
    then the map's way when the agent has it, then the goal in the agent's frame
    (task::write_observation's five numbers), then (RecurrentPPO) the previous action, one-hot."""
    import torch
    from stable_baselines3.common.torch_layers import BaseFeaturesExtractor

    class AgentFrame(BaseFeaturesExtractor):
        def __init__(self, space):
            goal_env = "observation" in space.spaces
            image = space["observation"].shape[0] - 2 if goal_env else space["latent"].shape[0]
            actions = 0 if goal_env else int(space["previous_action"].n)
            self.way = "way" in space.spaces
            super().__init__(space, int(image + (5 if self.way else 0) + 5 + actions))
            self.goal_env = goal_env

        def forward(self, obs):
            if self.goal_env:
                code, sc = obs["observation"][:, :-2], obs["observation"][:, -2:]
                position, goal, extra = obs["achieved_goal"], obs["desired_goal"], []
            else:
                code, sc, position, goal = obs["latent"], obs["heading"], obs["position"], obs["goal"]
                extra = [obs["previous_action"].reshape(code.shape[0], -1)]  # SB3 hands Discrete over one-hot
            s, c = sc[:, 0:1], sc[:, 1:2]
            to_goal = goal - position
            ahead = -s * to_goal[:, 0:1] + c * to_goal[:, 1:2]
            right = -c * to_goal[:, 0:1] - s * to_goal[:, 1:2]
            distance = torch.linalg.vector_norm(to_goal, dim=1, keepdim=True)
            safe = torch.clamp(distance, min=1e-6)
            sine = torch.where(distance > 0, right / safe, torch.zeros_like(right))
            cosine = torch.where(distance > 0, ahead / safe, torch.ones_like(ahead))
            way = [obs["way"]] if self.way else []
            return torch.cat([code] + way + [distance, sine, cosine, s, c] + extra, dim=1)

    return AgentFrame


class CpuClock:
    """This process's CPU seconds, the peer's evaluations left out."""

    def __init__(self):
        self.began, self.paused = time.process_time(), 0.0

    def now(self):
        return time.process_time() - self.began - self.paused


def read_episodes(path):
    with open(path) as f:
        data = json.load(f)
    if data.get("format") != "hernav-episodes-1":
        sys.exit(f"peer_sb3: {path}: not a hernav episodes file")
    folder = os.path.dirname(os.path.abspath(path))
    scenes = [os.path.join(folder, s["scene_id"]) for s in data["scenes"]]
    return data, scenes


def play(env, act, start, episodes, grid_m):
    """Greedy episodes of the file on `env` (its scenes the file's, in order): one row each;
    act(obs, first, info) chooses each action (info: the env's last, for the pose). An
    episode that collides without ending (collisions not fatal) and then runs out of steps is a
    "timeout" here; hernav eval's episodes.csv calls it a collision. Success and SPL agree."""
    rows = []
    for k, e in enumerate(episodes):
        h = e["hernav"]
        obs, info = env.reset(seed=k, options=dict(scene=h["scene"], start_pose=h["start_pose"],
                                                   goal_cell=h["goal_cell"], previous_action=h["previous_action"]))
        start()
        first, steps, moved, outcome = True, 0, 0, "timeout"
        last = info["pose"][:2].copy()
        while True:
            obs, _, terminated, truncated, info = env.step(act(obs, first, info))
            first, steps = False, steps + 1
            moved += int(not np.allclose(info["pose"][:2], last))
            last = info["pose"][:2].copy()
            if info["success"]:
                outcome = "success"
            elif info["collision"] and terminated:
                outcome = "collision"
            if terminated or truncated:
                break
        shortest = e["info"]["shortest_path_to_radius"]
        walked = moved * grid_m
        spl = shortest / max(shortest, walked) if outcome == "success" and max(shortest, walked) > 0 else \
            (1.0 if outcome == "success" else 0.0)
        rows.append(dict(episode=e["episode_id"], scene=h["scene"], room=e["scene_id"], outcome=outcome, steps=steps,
                         cells_moved=moved, shortest_path_m=shortest, spl=spl))
    return rows


def summary(rows, rows_not_fatal):
    n = len(rows)
    share = lambda rs, o: sum(r["outcome"] == o for r in rs) / n  # noqa: E731
    return {"episodes": n, "success_rate": share(rows, "success"), "collision_rate": share(rows, "collision"),
            "timeout_rate": share(rows, "timeout"), "spl": sum(r["spl"] for r in rows) / n,
            "collisions_not_fatal": {"success_rate": share(rows_not_fatal, "success"),
                                     "spl": sum(r["spl"] for r in rows_not_fatal) / n}}


def make_env(peer, agent_run, overrides, shared=None):
    import hernav

    kind = hernav.GoalEnv if peer == "dqn_her" else hernav.Env
    if shared is not None:
        return Heading(kind.sharing(shared.unwrapped))
    return Heading(kind(config=os.path.join(agent_run, "config.resolved.yaml"), latents_from=agent_run,
                        agent_codes=True, depth=True, overrides=overrides))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--peer", required=True, choices=sorted(PEERS))
    parser.add_argument("--agent-run", default=AGENT_RUN, help="the final agent's run folder (its config, encoder, "
                        "checkpoint transform, depth strip and training seconds)")
    parser.add_argument("--episodes-file", default=EPISODES_FILE, help="the validation rooms' episodes file")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--cpu-seconds", type=float, default=None,
                        help="training budget (default: the agent run's result.json seconds)")
    parser.add_argument("--evaluations", type=int, default=6,
                        help="evaluations on the file's first 100 episodes during training (the clock stops)")
    parser.add_argument("--final-episodes", type=int, default=0,
                        help="play only the file's first N episodes at the end (0: all; a quick check)")
    parser.add_argument("--out", default="runs/generalisation-peer")
    parser.add_argument("--play", action="append", default=[], metavar="NAME=FILE",
                        help="also play this episodes file at the end (repeatable): episodes-NAME.csv, play-NAME.json")
    parser.add_argument("--trained", action="store_true",
                        help="load the peer's policy.pt from its folder instead of training, then play --play files")
    args = parser.parse_args()
    plays = [tuple(spec.split("=", 1)) for spec in args.play]
    if any(len(spec) != 2 or not spec[0] for spec in plays):
        parser.error("--play: expected NAME=FILE")
    if args.trained and not plays:
        parser.error("--trained plays the --play files only; give at least one")
    for path in [os.path.join(args.agent_run, "agent_latest.ckpt"), args.episodes_file] + [f for _, f in plays]:
        if not os.path.isfile(path):
            parser.error(f"{path}: not found (run experiments/generalisation/final.yaml first)")
    result_file = os.path.join(args.agent_run, "result.json")
    budget = args.cpu_seconds or json.load(open(result_file))["seconds"]
    import torch

    torch.set_num_threads(1)
    out = os.path.join(args.out, f"{args.peer}-s{args.seed}")
    os.makedirs(out, exist_ok=True)
    data, scenes = read_episodes(args.episodes_file)
    grid_m = data["drawn_with"]["grid_size"]

    began = time.perf_counter()
    env = make_env(args.peer, args.agent_run, None)
    evaluation = {"sim.scenes": scenes, "task.collision_ends_episode": True}
    eval_env = make_env(args.peer, args.agent_run, evaluation)
    eval_env_not_fatal = make_env(args.peer, args.agent_run, dict(evaluation, **{"task.collision_ends_episode": False}))
    print(f"peer_sb3: set up in {time.perf_counter() - began:.0f} s; budget {budget:.0f} CPU s", file=sys.stderr)

    p = dict(PEERS[args.peer])
    extractor = dict(features_extractor_class=agent_frame_extractor())
    if args.peer == "dqn_her":
        from stable_baselines3 import DQN, HerReplayBuffer

        planned = p.pop("planned_steps")
        model = DQN("MultiInputPolicy", env, seed=args.seed, verbose=0, replay_buffer_class=HerReplayBuffer,
                    replay_buffer_kwargs=dict(n_sampled_goal=p.pop("n_sampled_goal"),
                                              goal_selection_strategy="future", copy_info_dict=True),
                    policy_kwargs=dict(net_arch=p.pop("net_arch"), **extractor), **p)

        def start():
            pass

        def act(obs, first, info=None):
            return int(model.predict(obs, deterministic=True)[0])
    else:
        from sb3_contrib import RecurrentPPO
        from stable_baselines3.common.vec_env import DummyVecEnv

        planned = 10**9
        n_envs = p.pop("n_envs")
        venv = DummyVecEnv([lambda: env] + [lambda: make_env(args.peer, None, None, env)] * (n_envs - 1))
        venv.seed(args.seed)
        model = RecurrentPPO("MultiInputLstmPolicy", venv, seed=args.seed, verbose=0,
                             policy_kwargs=dict(lstm_hidden_size=p.pop("lstm_hidden_size"), net_arch=p.pop("net_arch"),
                                                **extractor), **p)
        state = {"lstm": None}

        def start():
            state["lstm"] = None

        def act(obs, first, info=None):
            action, state["lstm"] = model.predict(obs, state=state["lstm"], episode_start=np.array([first]),
                                                  deterministic=True)
            return int(action)

    from stable_baselines3.common.callbacks import BaseCallback

    clock, curve = CpuClock(), []
    marks = [budget * (i + 1) / (args.evaluations + 1) for i in range(args.evaluations)]

    class EvaluateAndStop(BaseCallback):
        def _on_step(self):
            if marks and clock.now() >= marks[0]:
                marks.pop(0)
                stopped = time.process_time()
                rows = play(eval_env, act, start, data["episodes"][:100], grid_m)
                clock.paused += time.process_time() - stopped
                success = sum(r["outcome"] == "success" for r in rows) / len(rows)
                curve.append({"cpu_s": clock.now(), "env_steps": int(self.num_timesteps), "success_100": success})
                print(f"{args.peer} s{args.seed}: {clock.now():6.0f} of {budget:.0f} CPU s  "
                      f"{self.num_timesteps} steps  success {success:.2f} (100 episodes)", file=sys.stderr)
            return clock.now() < budget

    def play_both(fatal_env, not_fatal_env, episodes, csv_file):
        """The episodes under both collision rules, one row each, written to csv_file."""
        rows = play(fatal_env, act, start, episodes, grid_m)
        rows_not_fatal = play(not_fatal_env, act, start, episodes, grid_m)
        for r, q in zip(rows, rows_not_fatal):
            r.update(outcome_collisions_not_fatal=q["outcome"], steps_collisions_not_fatal=q["steps"],
                     spl_collisions_not_fatal=q["spl"])
        with open(csv_file, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        return summary(rows, rows_not_fatal)

    def play_files():
        for name, path in plays:
            file_data, file_scenes = read_episodes(path)
            rules = {"sim.scenes": file_scenes, "task.collision_ends_episode": True}
            cell = play_both(make_env(args.peer, args.agent_run, rules),
                             make_env(args.peer, args.agent_run, dict(rules, **{"task.collision_ends_episode": False})),
                             file_data["episodes"], os.path.join(out, f"episodes-{name}.csv"))
            cell.update(episodes_file=os.path.abspath(path), policy=os.path.abspath(weights))
            with open(os.path.join(out, f"play-{name}.json"), "w") as f:
                json.dump(cell, f, indent=1)
            print(f"{args.peer} s{args.seed}: {name}: success {cell['success_rate']:.3f} (collisions not fatal "
                  f"{cell['collisions_not_fatal']['success_rate']:.3f}), SPL {cell['spl']:.3f}", file=sys.stderr)

    weights = os.path.join(out, "policy.pt")
    if args.trained:
        if not os.path.isfile(weights):
            sys.exit(f"peer_sb3: {weights}: not found (train the peer first, without --trained)")
        model.policy.load_state_dict(torch.load(weights))
        play_files()
        return
    model.learn(total_timesteps=planned, callback=EvaluateAndStop())
    trained_s, steps = clock.now(), int(model.num_timesteps)
    torch.save(model.policy.state_dict(), weights)
    final = data["episodes"][:args.final_episodes or None]
    validation = play_both(eval_env, eval_env_not_fatal, final, os.path.join(out, "episodes.csv"))
    result = {"peer": args.peer, "seed": args.seed, "settings": PEERS[args.peer], "cpu_seconds": trained_s,
              "budget_cpu_seconds": budget, "train_steps": steps, "agent_run": os.path.abspath(args.agent_run),
              "episodes_file": os.path.abspath(args.episodes_file), "curve": curve,
              "validation-rooms": validation,
              "versions": {"stable_baselines3": __import__("stable_baselines3").__version__,
                           "torch": torch.__version__}}
    with open(os.path.join(out, "result.json"), "w") as f:
        json.dump(result, f, indent=1)
    v = result["validation-rooms"]
    print(f"{args.peer} s{args.seed}: {steps} steps in {trained_s:.0f} CPU s; validation success "
          f"{v['success_rate']:.3f} (collisions not fatal {v['collisions_not_fatal']['success_rate']:.3f}), "
          f"SPL {v['spl']:.3f}", file=sys.stderr)
    play_files()


if __name__ == "__main__":
    main()
