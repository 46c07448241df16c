#!/usr/bin/env python3
"""hernav's tuning round for the learning comparison (experiments/sb3-comparison/README.md): `hernav train` on a frozen
encoder, one variant of `--set` keys at a time, each run stopped at its first evaluation at or
above --target (with --hold N: when the mean of N in a row first is). The time is the training
seconds the trainer prints (evaluations left out), as in compare_sb3.py beside it. Variants and
seeds are interleaved (seed by seed, every variant), so a slow minute of a shared machine hits
them all.

    experiments/sb3-comparison/tune_hernav.py --encoder-run runs/preset-s1 --out runs/tune \
        --variant base= --variant lr5e-4=rl.update.learning_rate=5e-4 [--seeds 1 2 3] [--json out.json]

A variant is NAME=KEY=VALUE[,KEY=VALUE...] (NAME= for no change); --common keys go to every run.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time

# The trainer's evaluation line (episode, success, training seconds); compare_sb3.py reads it too,
# and tests/cli/run_folder_test.cpp checks that train prints it.
EVALUATION_LINE = re.compile(r"train: episode (\d+): greedy success ([0-9.e-]+).*after ([0-9.e+-]+) s of training")


def parse_variant(text):
    name, _, sets = text.partition("=")
    if not name:
        sys.exit(f"tune_hernav: --variant {text!r} has no name (NAME=KEY=VALUE,...)")
    return name, [s for s in sets.split(",") if s]


def run(binary, run_dir, seed, sets, target, hold, eval_every, max_episodes):
    """The run's evaluations up to the first at which the mean of the last `hold` is at or above
    target: [{episode, success, wall_s}]."""
    cmd = [binary, "train", "--run-dir", run_dir, "--restart", "--set", f"seed={seed}",
           "--set", f"rl.train.eval_every={eval_every}", "--set", f"rl.train.episodes={max_episodes}"]
    cmd += sum((["--set", s] for s in sets), [])
    curve, last_line = [], ""
    with subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) as p:
        for line in p.stdout:
            last_line = line.strip() or last_line
            m = EVALUATION_LINE.search(line)
            if not m:
                continue
            curve.append({"episode": int(m.group(1)), "success": float(m.group(2)), "wall_s": float(m.group(3))})
            if held(curve, hold) >= target:
                p.terminate()
                break
        p.wait()
    if not curve:
        sys.exit(f"tune_hernav: {' '.join(cmd)} printed no evaluation (exit {p.returncode}): {last_line}")
    return curve


def held(curve, hold):
    """The mean of the last `hold` evaluations (0 while there are fewer)."""
    return sum(p["success"] for p in curve[-hold:]) / hold if len(curve) >= hold else 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--encoder-run", required=True, help="run folder with the frozen encoder (ae_best.ckpt)")
    parser.add_argument("--out", required=True, help="folder for the runs")
    parser.add_argument("--variant", action="append", required=True, help="NAME=KEY=VALUE,... (repeatable)")
    parser.add_argument("--common", action="append", default=[], help="a --set key for every run (repeatable)")
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--target", type=float, default=0.97, help="the success a run stops at (see --hold)")
    parser.add_argument("--hold", type=int, default=1,
                        help="stop when the mean of this many evaluations in a row reaches --target "
                             "(1: the first single one; more is less moved by how often a run is read)")
    parser.add_argument("--eval-every", type=int, default=50, help="episodes between evaluations")
    parser.add_argument("--max-episodes", type=int, default=3000, help="a run that never reaches the target stops here")
    parser.add_argument("--json", help="write the results here")
    args = parser.parse_args()
    binary = os.environ.get("HERNAV_BINARY", "build/bin/hernav")
    encoder = os.path.abspath(os.path.join(args.encoder_run, "ae_best.ckpt"))
    if not os.path.exists(encoder):
        sys.exit(f"tune_hernav: {encoder} does not exist (hernav train-ae first)")
    variants = dict(parse_variant(v) for v in args.variant)
    common = [f"rl.train.encoder={encoder}"] + args.common  # the file's absolute path, for the runs
    results = {name: {"set": sets, "runs": []} for name, sets in variants.items()}
    for seed in args.seeds:
        for name, sets in variants.items():
            began = time.perf_counter()
            curve = run(binary, os.path.join(args.out, f"{name}-s{seed}"), seed, common + sets, args.target,
                        args.hold, args.eval_every, args.max_episodes)
            reached = held(curve, args.hold) >= args.target
            results[name]["runs"].append({"seed": seed, "curve": curve,
                                          "time_to_target_s": curve[-1]["wall_s"] if reached else None})
            print(f"seed {seed}  {name:16s} {'reached' if reached else 'missed '} {args.target} at episode "
                  f"{curve[-1]['episode']:5d} after {curve[-1]['wall_s']:6.1f} s of training "
                  f"({time.perf_counter() - began:.0f} s with evaluations)", file=sys.stderr)
    print(f"{'variant':16s} median s to {args.target}  (per seed)")
    for name, r in results.items():
        times = [x["time_to_target_s"] for x in r["runs"]]
        known = [t for t in times if t is not None]
        median = f"{statistics.median(known):6.1f}" if len(known) == len(times) else "  miss"
        print(f"{name:16s} {median}  ({' / '.join('miss' if t is None else f'{t:.0f}' for t in times)})")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"target": args.target, "hold": args.hold, "eval_every": args.eval_every,
                       "encoder_run": args.encoder_run, "common": args.common, "seeds": args.seeds,
                       "variants": results}, f, indent=1)


if __name__ == "__main__":
    main()
