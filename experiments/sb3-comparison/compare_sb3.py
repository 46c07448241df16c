#!/usr/bin/env python3
"""hernav's own trainer beside Stable-Baselines3 on the same task: the default room and rules
(configs/default.yaml), the same frozen encoder's codes as observations, the same greedy
evaluation (100 episodes of hernav eval's own draws, rl.eval.seed, a collision ends the episode),
the same two cores, one run at a time.

    experiments/sb3-comparison/compare_sb3.py --encoder-run runs/compare/encoder --out runs/compare \
        [--seeds 1 2 3] [--peer-minutes 10] [--only hernav|dqn_her|recurrent_ppo]
        [--peer-set dqn_her.learning_rate=3e-4 ...]   (a tuning run: one peer setting changed)

- hernav: `hernav train` (DRQN + HER, the default preset; evaluated every 50 episodes instead of
  250), timed by the training seconds it prints at each evaluation (its episode loop, evaluations
  left out, as the peers' clocks leave theirs out); the seconds since launch are kept beside.
- dqn_her: SB3 DQN with HerReplayBuffer (future, k = 4) on hernav.GoalEnv: the code as
  "observation", position as "achieved_goal", goal as "desired_goal".
- recurrent_ppo: sb3-contrib RecurrentPPO (LSTM policy) on hernav.Env: code, position, goal,
  previous action, in 8 envs.

Peers are evaluated every --eval-every environment steps; their clock stops while they are
evaluated. The default, 1,000 steps, is about as often in training seconds as hernav's every 50
episodes: the time to a level is that of the first 100-episode evaluation at or above it, and a
run evaluated more often gets more such draws, so it crosses sooner on noise alone. With
--final-episodes N every run's final policy is evaluated once more on N episodes (the same
draws, extended), for a final success with a narrow interval. Their settings are PEERS
below. Results: <out>/results.json; the figure and table: compare_report.py beside this script.
Needs python/requirements-compare.txt (experiments/sb3-comparison/README.md says how to install it).
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tune_hernav import EVALUATION_LINE  # noqa: E402  (the script beside this one)

EVAL_SEED = 12345  # rl.eval.seed of the default config
EVAL_EPISODES = 100

# The peers' settings. The thesis's and hernav's values where the algorithm has the same knob
# (γ 0.98, step size 1e-3 for the Q-learner, batch 32, replay 2e5, HER future k = 4, hidden 256,
# LSTM 128); SB3's documented defaults elsewhere. experiments/sb3-comparison/README.md says what was tried.
PEERS = {
    # planned_steps sets the length of SB3's schedules (ε decays over exploration_fraction of it:
    # 30,000 steps, about where hernav's ε of 1 - 1/150 per episode is down to 0.05); the wall-clock
    # budget ends the run, usually before it.
    "dqn_her": dict(learning_rate=1e-3, buffer_size=200_000, learning_starts=2_000, batch_size=32, gamma=0.98,
                    train_freq=1, gradient_steps=1, target_update_interval=1_000, exploration_fraction=0.2,
                    exploration_final_eps=0.01, net_arch=[256, 256], n_sampled_goal=4, planned_steps=150_000),
    "recurrent_ppo": dict(n_envs=8, n_steps=128, batch_size=256, n_epochs=4, learning_rate=3e-4, gamma=0.98,
                          gae_lambda=0.95, ent_coef=0.01, lstm_hidden_size=128, net_arch=[256]),
}


def env_kwargs(encoder_run, evaluation=False):
    kwargs = dict(scene=None, latents_from=encoder_run, standardize_latents=True)
    if evaluation:
        kwargs["task__collision_ends_episode"] = True  # the thesis's evaluation protocol, as hernav eval
    return kwargs


def evaluate(act, env, start_episode, episodes=EVAL_EPISODES):
    """Greedy successes over the first `episodes` of hernav eval's episodes: act(obs, first_step) -> action.
    Every episode is reset with its own seed, so one env serves all of a run's evaluations (a new
    one would encode every pose again)."""
    import hernav

    successes = 0
    for k in range(episodes):
        obs, _ = env.reset(seed=hernav._hernav.stream_seed(EVAL_SEED, k))
        start_episode()
        first = True
        while True:
            obs, _, terminated, truncated, info = env.step(act(obs, first))
            first = False
            if terminated or truncated:
                successes += bool(info["success"])
                break
    return successes


def final_evaluation(evaluate_now, model, episodes):
    """--final-episodes: the final policy's successes over that many episodes (None for 0)."""
    return {"episodes": episodes, "successes": evaluate_now(model, episodes)} if episodes else None


HERNAV_SET = []  # --hernav-set: extra `hernav train --set` keys


def run_hernav(seed, encoder_run, out, minutes, eval_every, final_episodes):
    run = os.path.join(out, f"hernav-s{seed}")
    binary = os.environ.get("HERNAV_BINARY", "build/bin/hernav")
    # hernav train builds the encoder with the architecture its checkpoint holds, whatever the preset's is.
    sets = [f"rl.train.encoder={os.path.abspath(os.path.join(encoder_run, 'ae_best.ckpt'))}"] + HERNAV_SET
    cmd = [binary, "train", "--run-dir", run, "--restart", "--set", f"seed={seed}",
           "--set", f"rl.train.eval_every={eval_every}"] + sum((["--set", item] for item in sets), [])
    began = time.perf_counter()
    marks = []
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) as p:
        for line in p.stdout:
            m = EVALUATION_LINE.search(line)
            if m:
                marks.append((float(m.group(3)), time.perf_counter() - began, int(m.group(1)), float(m.group(2))))
                print(f"hernav s{seed}: {marks[-1][0]:7.1f} s  episode {m.group(1)}  success {m.group(2)}",
                      file=sys.stderr)
    if p.returncode != 0:
        sys.exit(f"compare: {' '.join(cmd)} failed")
    steps, total = {}, 0
    with open(os.path.join(run, "train.csv")) as f:
        for row in csv.DictReader(f):
            total += int(row["steps"])
            steps[int(row["episode"])] = total
    curve = [{"wall_s": w, "wall_s_since_launch": l, "env_steps": steps[e], "success": s} for w, l, e, s in marks]
    final = None
    if final_episodes:
        out_json = subprocess.run([binary, "-q", "eval", "--run-dir", run, "--episodes", str(final_episodes), "--json"]
                                  + sum((["--set", item] for item in sets), []),
                                  capture_output=True, text=True, check=True).stdout
        rate = json.loads(out_json.strip().splitlines()[-1])["success_rate"]
        final = {"episodes": final_episodes, "successes": round(rate * final_episodes)}
    return curve, final


class _Clock:
    """Training wall time with evaluation left out."""

    def __init__(self):
        self.began, self.paused = time.perf_counter(), 0.0

    def now(self):
        return time.perf_counter() - self.began - self.paused


def _callback(evaluate_now, every, budget_s, curve, clock, name):
    from stable_baselines3.common.callbacks import BaseCallback

    class EvalAndStop(BaseCallback):
        def __init__(self):
            super().__init__()
            self.next = every

        def _on_step(self):
            if self.num_timesteps >= self.next:
                self.next += every
                stopped = time.perf_counter()
                success = evaluate_now(self.model) / EVAL_EPISODES
                clock.paused += time.perf_counter() - stopped
                curve.append({"wall_s": clock.now(), "env_steps": int(self.num_timesteps), "success": success})
                print(f"{name}: {clock.now():7.1f} s  {self.num_timesteps} steps  success {success:.2f}", file=sys.stderr)
            return clock.now() < budget_s

    return EvalAndStop()


def run_dqn_her(seed, encoder_run, out, minutes, eval_every, final_episodes):
    import hernav
    from stable_baselines3 import DQN, HerReplayBuffer

    p = dict(PEERS["dqn_her"])
    planned = p.pop("planned_steps")
    env = hernav.GoalEnv(**env_kwargs(encoder_run))
    model = DQN("MultiInputPolicy", env, seed=seed, verbose=0, replay_buffer_class=HerReplayBuffer,
                replay_buffer_kwargs=dict(n_sampled_goal=p.pop("n_sampled_goal"), goal_selection_strategy="future",
                                          copy_info_dict=True),
                policy_kwargs=dict(net_arch=p.pop("net_arch")), **p)
    curve, clock = [], _Clock()
    eval_env = hernav.GoalEnv(**env_kwargs(encoder_run, evaluation=True))

    def evaluate_now(m, episodes=EVAL_EPISODES):
        return evaluate(lambda obs, first: int(m.predict(obs, deterministic=True)[0]), eval_env, lambda: None,
                        episodes)

    model.learn(total_timesteps=planned, callback=_callback(evaluate_now, eval_every, 60 * minutes, curve, clock,
                                                            f"dqn_her s{seed}"))
    return curve, final_evaluation(evaluate_now, model, final_episodes)


def run_recurrent_ppo(seed, encoder_run, out, minutes, eval_every, final_episodes):
    import hernav
    from sb3_contrib import RecurrentPPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    p = dict(PEERS["recurrent_ppo"])
    n_envs = p.pop("n_envs")
    venv = DummyVecEnv([lambda: hernav.Env(**env_kwargs(encoder_run)) for _ in range(n_envs)])
    venv.seed(seed)
    model = RecurrentPPO("MultiInputLstmPolicy", venv, seed=seed, verbose=0,
                         policy_kwargs=dict(lstm_hidden_size=p.pop("lstm_hidden_size"), net_arch=p.pop("net_arch")),
                         **p)
    curve, clock = [], _Clock()
    eval_env = hernav.Env(**env_kwargs(encoder_run, evaluation=True))

    def evaluate_now(m, episodes=EVAL_EPISODES):
        state = {"lstm": None}

        def start():
            state["lstm"] = None

        def act(obs, first):
            action, state["lstm"] = m.predict(obs, state=state["lstm"], episode_start=np.array([first]),
                                              deterministic=True)
            return int(action)

        return evaluate(act, eval_env, start, episodes)

    model.learn(total_timesteps=10**9, callback=_callback(evaluate_now, eval_every, 60 * minutes, curve, clock,
                                                          f"recurrent_ppo s{seed}"))
    return curve, final_evaluation(evaluate_now, model, final_episodes)


def apply_peer_set(items, error):
    """--peer-set PEER.KEY=VALUE: change one of PEERS' settings (the value read as a Python literal)."""
    import ast

    for item in items or []:
        m = re.fullmatch(r"(\w+)\.(\w+)=(.+)", item)
        if not m or m.group(1) not in PEERS:
            error(f"--peer-set {item}: expected PEER.KEY=VALUE with PEER one of {', '.join(PEERS)}")
        peer, key, text = m.groups()
        if key not in PEERS[peer]:
            error(f"--peer-set {item}: {peer} has no setting '{key}' (it has {', '.join(PEERS[peer])})")
        try:
            value = ast.literal_eval(text)
        except (ValueError, SyntaxError):
            error(f"--peer-set {item}: '{text}' is not a number, list or quoted string")
        PEERS[peer][key] = value


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--encoder-run", required=True, help="run folder with the frozen encoder (hernav train-ae)")
    parser.add_argument("--out", required=True, help="folder for the hernav runs and results.json")
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--peer-minutes", type=float, default=10.0, help="training wall time of each peer run")
    parser.add_argument("--eval-every", type=int, default=1_000,
                        help="peer environment steps between evaluations (1,000: about as often in training "
                             "seconds as hernav's 50 episodes)")
    parser.add_argument("--hernav-eval-every", type=int, default=50,
                        help="hernav episodes between evaluations (its clock stops for them, as the peers')")
    parser.add_argument("--final-episodes", type=int, default=0,
                        help="evaluate each run's final policy once more on this many episodes (0: not)")
    parser.add_argument("--only", choices=["hernav", "dqn_her", "recurrent_ppo"], action="append")
    parser.add_argument("--threads", type=int, default=2, help="PyTorch threads (hernav uses the config's, 2)")
    parser.add_argument("--peer-set", action="append", metavar="PEER.KEY=VALUE",
                        help="change one peer setting for this call (repeatable; recorded in results.json)")
    parser.add_argument("--hernav-set", action="append", default=[], metavar="KEY=VALUE",
                        help="a `hernav train --set` key for hernav's runs (repeatable; recorded in results.json)")
    args = parser.parse_args()
    apply_peer_set(args.peer_set, parser.error)
    HERNAV_SET.extend(args.hernav_set)
    if not os.path.isfile(os.path.join(args.encoder_run, "ae_best.ckpt")):
        parser.error(f"--encoder-run {args.encoder_run}: no ae_best.ckpt (run hernav collect and train-ae there)")
    import torch

    torch.set_num_threads(args.threads)
    os.makedirs(args.out, exist_ok=True)
    results_file = os.path.join(args.out, "results.json")
    results = json.load(open(results_file)) if os.path.isfile(results_file) else {"peers": PEERS, "runs": {}}
    results["peers"] = PEERS
    results["hernav_set"] = HERNAV_SET
    for seed in args.seeds:
        for name in args.only or ["hernav", "dqn_her", "recurrent_ppo"]:
            runner = {"hernav": run_hernav, "dqn_her": run_dqn_her, "recurrent_ppo": run_recurrent_ppo}[name]
            extra = (args.hernav_eval_every if name == "hernav" else args.eval_every,)
            curve, final = runner(seed, args.encoder_run, args.out, args.peer_minutes, *extra, args.final_episodes)
            results["runs"][f"{name}/{seed}"] = {"name": name, "seed": seed, "curve": curve, "final": final,
                                                 "peer_minutes": args.peer_minutes, "threads": args.threads}
            with open(results_file, "w") as f:  # after every run: a long comparison can be stopped
                json.dump(results, f, indent=1)


if __name__ == "__main__":
    main()
