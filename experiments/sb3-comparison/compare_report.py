#!/usr/bin/env python3
"""The figure and table of compare_sb3.py's results: greedy success against training
wall time and against environment steps, per method (median over seeds, each seed faint), and
for each method its final success and when it first reached the best peer's final success; per
seed, how much sooner hernav got there (by one evaluation, and by the mean of three in a row); with
compare_sb3.py --final-episodes, the final policies' success pooled over seeds, with its interval
and a two-proportion test of hernav against the best peer.

    experiments/sb3-comparison/compare_report.py runs/compare/results.json \
        --figure experiments/sb3-comparison/figures/compare.png

Several results files (runs of other seeds with the same settings) are read as one.
"""
import argparse
import json
import statistics
import sys

LABELS = {"hernav": "hernav train (DRQN + HER)", "dqn_her": "SB3 DQN + HER", "recurrent_ppo": "sb3-contrib RecurrentPPO"}


def first_time(curve, level, window=1):
    """(wall_s, env_steps) of the first evaluation at which the mean of the last `window`
    evaluations is at or above `level`, or None. With window 1 a run read more often gets more
    noisy draws at the level; a window of 3 asks for it to hold (experiments/sb3-comparison/README.md)."""
    for i in range(window - 1, len(curve)):
        if sum(p["success"] for p in curve[i - window + 1:i + 1]) / window >= level - 1e-9:
            return curve[i]["wall_s"], curve[i]["env_steps"]
    return None


def final(curve, last=3):
    """The mean of the last `last` evaluations: one evaluation of 100 episodes is noisy."""
    tail = [p["success"] for p in curve[-last:]]
    return sum(tail) / len(tail) if tail else float("nan")


def wilson(successes, n, z=1.96):
    """The 95 % Wilson score interval of a success rate."""
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * (p * (1 - p) / n + z * z / (4 * n * n)) ** 0.5
    return centre - half, centre + half


def by_method_of(runs):
    """The runs grouped by method name, in the order they first appear."""
    by_method = {}
    for run in runs:
        by_method.setdefault(run["name"], []).append(run)
    return by_method


def best_peer_and_level(by_method):
    """The peer with the highest median final success, and that success (the level hernav is timed to)."""
    finals = {m: statistics.median(final(r["curve"]) for r in rs) for m, rs in by_method.items()}
    peers = [m for m in finals if m != "hernav"]
    best_peer = max(peers, key=lambda m: finals[m]) if peers else None
    return best_peer, (finals[best_peer] if best_peer else None), finals


def sooner(by_method, best_peer, level, window):
    """Per seed, (seed, hernav's first time, the peer's first time or None) to `level`; and the
    ratios peer / hernav of the seeds where both reached it."""
    rows, ratios = [], []
    for seed in sorted({r["seed"] for rs in by_method.values() for r in rs}):
        h = [first_time(r["curve"], level, window) for r in by_method["hernav"] if r["seed"] == seed]
        p = [first_time(r["curve"], level, window) for r in by_method[best_peer] if r["seed"] == seed]
        if h and p and h[0]:
            rows.append((seed, h[0], p[0]))
            if p[0]:
                ratios.append(p[0][0] / h[0][0])
    return rows, ratios


def pooled_finals(by_method):
    """Each method's final policies pooled over its seeds: (successes, episodes, seeds)."""
    pooled = {}
    for m, rs in by_method.items():
        finals = [r["final"] for r in rs if r.get("final")]
        if finals:
            pooled[m] = (sum(f["successes"] for f in finals), sum(f["episodes"] for f in finals), len(finals))
    return pooled


def final_table(by_method, best_peer):
    """Each method's final policies on --final-episodes episodes per seed, pooled over its seeds."""
    pooled = pooled_finals(by_method)
    if not pooled:
        return
    print("\n| method | seeds | final policy's greedy success, pooled (95 % Wilson) | per seed |")
    print("|---|---|---|---|")
    for m, (k, n, seeds) in pooled.items():
        low, high = wilson(k, n)
        per_seed = ", ".join(f"{r['final']['successes'] / r['final']['episodes']:.3f}"
                             for r in sorted(by_method[m], key=lambda r: r["seed"]) if r.get("final"))
        print(f"| {LABELS.get(m, m)} | {seeds} | {k / n:.3f} ({low:.3f}–{high:.3f}) of {n:,} episodes | {per_seed} |")
    if "hernav" in pooled and best_peer in pooled:
        (k1, n1, _), (k2, n2, _) = pooled["hernav"], pooled[best_peer]
        p = (k1 + k2) / (n1 + n2)
        z = (k1 / n1 - k2 / n2) / (p * (1 - p) * (1 / n1 + 1 / n2)) ** 0.5 if 0 < p < 1 else float("nan")
        print(f"\nhernav minus {LABELS[best_peer]}: {100 * (k1 / n1 - k2 / n2):+.1f} points, z = {z:.1f} "
              "(two-proportion test, pooled)")


def read_runs(paths):
    """The runs of every results file, one list; a method and seed in two files is an error, not a
    silent double count."""
    runs, seen = [], {}
    for path in paths:
        try:
            with open(path) as f:
                file_runs = json.load(f)["runs"].values()
        except (OSError, ValueError, KeyError) as e:
            sys.exit(f"compare_report: {path}: not a compare_sb3.py results file ({e})")
        for run in file_runs:
            key = (run["name"], run["seed"])
            if key in seen:
                sys.exit(f"compare_report: {run['name']} seed {run['seed']} is in both {seen[key]} and {path}")
            seen[key] = path
            runs.append(run)
    return runs


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="+", help="compare_sb3.py's results.json; several are pooled")
    parser.add_argument("--figure")
    args = parser.parse_args()
    runs = read_runs(args.results)
    by_method = by_method_of(runs)
    best_peer, _, finals = best_peer_and_level(by_method)
    print("| method | seeds | final greedy success (median; mean of last 3 evaluations) | training wall time | "
          f"first reached {LABELS.get(best_peer, best_peer)}'s final (median wall s / env steps) |")
    print("|---|---|---|---|---|")
    for m, rs in by_method.items():
        reached = [first_time(r["curve"], finals[best_peer]) for r in rs] if best_peer else []
        got = [x for x in reached if x]
        when = (f"{statistics.median(x[0] for x in got):,.0f} s / {statistics.median(x[1] for x in got):,.0f} "
                f"({len(got)} of {len(rs)} seeds)") if got else "never"
        wall = statistics.median(r["curve"][-1]["wall_s"] for r in rs if r["curve"])
        print(f"| {LABELS.get(m, m)} | {len(rs)} | {finals[m]:.2f} | {wall:,.0f} s | {when} |")
    if best_peer and "hernav" in by_method:
        # Per seed: how much sooner hernav got to the best peer's final success than that peer did.
        level = finals[best_peer]
        for window in (1, 3):
            held = "" if window == 1 else f", the mean of {window} evaluations in a row"
            print(f"\nper seed, time to {level:.3f} greedy success (the best peer's final{held}):")
            rows, ratios = sooner(by_method, best_peer, level, window)
            for seed, h, p in rows:
                peer, ratio = "not reached", ""
                if p:
                    peer = f"{p[0]:,.0f} s / {p[1]:,} steps"
                    ratio = f", {p[0] / h[0]:.1f}x sooner, {p[1] / h[1]:.1f}x fewer steps"
                print(f"- seed {seed}: hernav {h[0]:,.0f} s / {h[1]:,} steps; {LABELS[best_peer]} {peer}{ratio}")
            if ratios:
                print(f"- median over {len(ratios)} seed{'s' if len(ratios) > 1 else ''}: {statistics.median(ratios):.1f}x sooner")
    final_table(by_method, best_peer)
    if args.figure:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        for m, rs in by_method.items():
            for i, r in enumerate(sorted(rs, key=lambda r: r["seed"])):
                xs = [[p["wall_s"] for p in r["curve"]], [p["env_steps"] for p in r["curve"]]]
                ys = [p["success"] for p in r["curve"]]
                for ax, x in zip(axes, xs):
                    ax.plot(x, ys, color=f"C{list(by_method).index(m)}", alpha=0.8 if i == 0 else 0.35,
                            label=LABELS.get(m, m) if i == 0 else None)
        axes[0].set_xscale("log")
        axes[0].set_xlabel("training wall time, s (2 cores; log scale)")
        axes[1].set_xlabel("environment steps")
        for ax in axes:
            ax.set_ylabel("greedy success (100 episodes)")
            ax.set_ylim(0, 1)
            ax.grid(alpha=0.3)
        axes[1].legend(loc="lower right")
        fig.suptitle("living room, default task; the same frozen encoder's codes; one line per seed")
        fig.tight_layout()
        fig.savefig(args.figure, dpi=120)


if __name__ == "__main__":
    main()
