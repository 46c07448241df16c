#!/usr/bin/env python3
"""Python-level steps per second of hernav.Env and hernav.VectorEnv beside MiniWorld's
MiniWorld-OneRoom-v0, at the same resolutions, headless, on the same machine in the same minutes.

Every case runs in a process of its own (its own GL contexts), and the cases are interleaved over
--rounds rounds, so a slow minute of a shared machine hits them all; the table gives each case's
median. Random actions, a reset at every episode end, as a user's loop would do them.

    experiments/python-throughput/bench_python.py [--seconds 5] [--rounds 3] [--run-dir RUN] [--json out.json]

--run-dir names a trained run whose encoder gives the latents (hernav train-ae); without it the
latent cases are left out. Needs miniworld: pip install -r python/requirements-compare.txt
(experiments/python-throughput/README.md).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

SCENE = "living_room"


def steps_per_second(env, seconds, vector=False):
    import numpy as np

    rng = np.random.default_rng(0)
    env.reset(seed=1)
    steps, began = 0, time.perf_counter()
    n = env.num_envs if vector else 1
    while time.perf_counter() - began < seconds:
        for _ in range(16):
            if vector:
                env.step(rng.integers(0, 3, n))
            else:
                _, _, terminated, truncated, _ = env.step(int(rng.integers(0, 3)))
                if terminated or truncated:
                    env.reset()
        steps += 16 * n
    return steps / (time.perf_counter() - began)


def run_case(case, seconds, run_dir):
    kind, res, mode, count = case.split(":")
    res, count = int(res), int(count)
    if kind == "miniworld":
        import pyglet

        pyglet.options["headless"] = True
        import gymnasium as gym
        import miniworld  # noqa: F401  (registers the ids)

        env = gym.make("MiniWorld-OneRoom-v0", obs_width=res, obs_height=res)
        return steps_per_second(env, seconds)
    import hernav

    live = mode.startswith("live")  # live1: on one display (sim.render_threads: 1)
    settings = {"sim__camera__width": res, "sim__camera__height": res, "sim__pose_cache": not live}
    if mode == "live1":
        settings["sim__render_threads"] = 1
    if mode == "latent":
        settings.update(latents_from=run_dir, standardize_latents=True)
    if kind == "env":
        env = hernav.Env(SCENE, **settings)
    else:
        env = hernav.VectorEnv(count, SCENE, copy=False, **settings)
    if not live:
        env.fill_pose_cache()
    return steps_per_second(env, seconds, vector=kind == "vector")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seconds", type=float, default=5.0, help="seconds per case and round")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds (the median is reported)")
    parser.add_argument("--run-dir", help="a trained run folder, for the latent cases")
    parser.add_argument("--json", help="write the results here")
    parser.add_argument("--case", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.case:
        print(run_case(args.case, args.seconds, args.run_dir))
        return
    if args.run_dir and not os.path.isfile(os.path.join(args.run_dir, "config.resolved.yaml")):
        parser.error(f"--run-dir {args.run_dir}: not a run folder")
    cases = [
        ("MiniWorld-OneRoom-v0", "miniworld:64:live:1"),
        ("MiniWorld-OneRoom-v0", "miniworld:256:live:1"),
        ("hernav.Env, live", "env:64:live:1"),
        ("hernav.Env, live", "env:256:live:1"),
        ("hernav.Env, pose cache", "env:64:cache:1"),
        ("hernav.Env, pose cache", "env:256:cache:1"),
        ("hernav.VectorEnv(16), live", "vector:64:live:16"),
        ("hernav.VectorEnv(16), live", "vector:256:live:16"),
        ("hernav.VectorEnv(64), live", "vector:256:live:64"),
        ("hernav.VectorEnv(64), live, one display", "vector:256:live1:64"),
        ("hernav.VectorEnv(16), pose cache", "vector:256:cache:16"),
    ]
    if args.run_dir:
        cases += [("hernav.VectorEnv(64), latents", "vector:64:latent:64"),
                  ("hernav.VectorEnv(256), latents", "vector:64:latent:256")]
    results = {case: [] for _, case in cases}
    for r in range(args.rounds):
        for name, case in cases:
            out = subprocess.run([sys.executable, __file__, "--case", case, "--seconds", str(args.seconds)]
                                 + (["--run-dir", args.run_dir] if args.run_dir else []),
                                 capture_output=True, text=True)
            if out.returncode != 0:
                sys.exit(f"bench_python: {case} failed:\n{out.stderr.strip()}")
            results[case].append(float(out.stdout.strip().splitlines()[-1]))
            print(f"round {r + 1}/{args.rounds}  {name:34s} {case.split(':')[1]:>4s}²  "
                  f"{results[case][-1]:12,.0f} steps/s", file=sys.stderr)
    miniworld = {case.split(":")[1]: statistics.median(v) for case, v in results.items() if case.startswith("miniworld")}
    rows = []
    print("| what | resolution | steps/s (median) | × MiniWorld |\n|---|---|---|---|")
    for name, case in cases:
        res = case.split(":")[1]
        median = statistics.median(results[case])
        ratio = median / miniworld[res] if res in miniworld else None
        rows.append({"case": name, "spec": case, "resolution": int(res), "steps_per_s": results[case],
                     "median": median, "vs_miniworld": ratio})
        print(f"| {name} | {res}² | {median:,.0f} | {'' if ratio is None else f'{ratio:.1f}×'} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"seconds": args.seconds, "rounds": args.rounds, "cpus": os.cpu_count(), "results": rows}, f,
                      indent=1)


if __name__ == "__main__":
    main()
