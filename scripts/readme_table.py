#!/usr/bin/env python3
"""The README's results table, made from the studies' results files (experiments/<study>/).

    scripts/readme_table.py           rewrites the table between the README's two markers
    scripts/readme_table.py --check   exits 1, saying where, when the README's table is not what
                                      the files give (the ctest docs.readme_table)
    scripts/readme_table.py --print   prints the table

Needs nothing beyond Python's standard library. Each row names the study it comes from; a figure
changes in the README only by changing its study's results file and running this script.
"""
import argparse
import csv
import importlib.util
import json
import os
import statistics
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
README = os.path.join(ROOT, "README.md")
BEGIN = "<!-- results table: made by scripts/readme_table.py from experiments/; do not edit by hand -->"
END = "<!-- end of results table -->"


def load(study, name):
    with open(os.path.join(ROOT, "experiments", study, name)) as f:
        return json.load(f)


def link(study):
    return f"[{study}](experiments/{study}/)"


def pct(x):
    return f"{100 * x:.1f} %"


def default_preset_study():
    """experiments/default-preset/summarise.py: how it digests the preset and picks a machine's runs."""
    path = os.path.join(ROOT, "experiments", "default-preset", "summarise.py")
    spec = importlib.util.spec_from_file_location("summarise", path)
    summarise = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(summarise)
    return summarise


def span(values, fmt):
    low, high = min(values), max(values)
    return fmt.format(low) if fmt.format(low) == fmt.format(high) else fmt.format(low) + "–" + fmt.format(high)


def machines(entries):
    """The (class, model name) pairs of results rows, by class (AMX first), then as first seen: one
    class's machines differ by up to 2x (a Zen 1 and a Zen 3 are both "AMD EPYC, AVX2")."""
    order = ("AMX", "AVX512-BF16", "AVX-512", "AVX2")
    seen = list(dict.fromkeys((e["cpu"], e["cpu_model"]) for e in entries if e["cpu"] in order))
    return sorted(seen, key=lambda m: order.index(m[0]))


def default_preset_rows():
    """The current default pipeline per CPU, over the seeds of the revision it measured last
    (experiments/default-preset)."""
    study = default_preset_study()
    runs = [r for r in load("default-preset", "results.json")["runs"] if r.get("preset") == study.preset_digest()]
    rows = []
    for isa, model in machines(runs):
        mine = study.latest_revision([r for r in runs if (r["cpu"], r["cpu_model"]) == (isa, model)])
        seeds = sorted(r["seed"] for r in mine)
        consecutive = len(seeds) > 2 and seeds == list(range(seeds[0], seeds[-1] + 1))
        seed_list = f"{seeds[0]}–{seeds[-1]}" if consecutive else ", ".join(map(str, seeds))
        timed = [r["pipeline_s"] for r in mine if r.get("pipeline_s")]
        took = f"; {span(timed, '{:.0f}')} s" if timed else ""
        # The arithmetic where the class has a choice (AVX2 and AVX-512 run fp32 only).
        arithmetic = f"{mine[0]['precision']}, " if isa in ("AMX", "AVX512-BF16") else ""
        date = max(r["date"] for r in mine)
        rows.append((f"`make demo` seeds {seed_list}, {isa}, {model}, {arithmetic}{date}",
                     f"{span([r['test_psnr_db'] for r in mine], '{:.1f}')} dB unseen; "
                     f"{span([100 * r['success_rate'] for r in mine], '{:.1f}')} % success{took}",
                     "thesis: 72 %", link("default-preset")))
    return rows


def fresh_clone_rows():
    """A fresh clone's whole make demo on a bare machine, the latest per CPU (experiments/default-preset)."""
    clones = load("default-preset", "results.json").get("fresh_clones", [])
    rows = []
    for isa, model in machines(clones):
        c = sorted((c for c in clones if (c["cpu"], c["cpu_model"]) == (isa, model)), key=lambda c: c["date"])[-1]
        minutes, seconds = divmod(round(c["make_demo_s"]), 60)
        rows.append((f"`make demo` on a {c['machine']}, {isa}, {model}, {c['date']}",
                     f"{minutes} min {seconds} s: apt {c['deps_s']:.0f} s, build {c['build_s']:.0f} s, "
                     f"pipeline {c['pipeline_s']:.0f} s", "target: 12 min", link("default-preset")))
    return rows


def table_a4_rows():
    """Table A.4's rows 1-5 under hernav's rules on held-out goals (experiments/table-a4)."""
    rows = []
    for c in load("table-a4", "results.json")["configs"]:
        if c.get("group") == "table" and c["rules"] == "hernav" and c["row"] in {"1", "2", "3", "4", "5"}:
            short = (c["description"].replace(" reward", "").replace("images and positions", "images + positions")
                     .replace("extended actions (6)", "6 actions"))
            rows.append((f"table A.4 row {c['row']}: {short}",
                         f"{pct(c['val_success_mean'])} ± {100 * c['val_success_std']:.1f} (held-out goals)",
                         f"thesis: {100 * c['thesis_success']:.0f} %", link("table-a4")))
    return rows


def unseen_rooms_row():
    """The best agent of the room-scaling study on rooms it never saw (experiments/room-scaling/budget)."""
    c = next(c for c in load("room-scaling", "budget/results.json")["configs"] if c["name"] == "rooms-300-long")
    return [("rooms never seen, earlier protocol (300 rooms)",
             f"{pct(c['mean']['test']['success_rate'])} on 100 test rooms, "
             f"{pct(c['mean']['bundled']['success_rate'])} on the 4 bundled",
             "thesis: 1 of 50", link("room-scaling"))]


def sealed_test_row(folder, name, label):
    """A final agent of the generalisation study on its sealed test (experiments/generalisation/<folder>)."""
    path = os.path.join(ROOT, "experiments", "generalisation", folder, "results.json")
    if not os.path.isfile(path):
        return []
    sealed = {c["set"]: c for c in load("generalisation", f"{folder}/results.json")["episode_sets"]
              if c["final"] and c["name"] == name}
    test, hand = sealed["test"], sealed["hand-made"]
    low, high = test["success_ci95"]
    with open(os.path.join(ROOT, "experiments", "generalisation", folder, "episodes", f"{name}-hand-made-rooms.csv")) as f:
        rooms = len({r["scene"] for r in csv.DictReader(f)})
    return [(label, f"{pct(test['success'])} [{100 * low:.1f}, {100 * high:.1f}] on 200 test rooms; "
                    f"{pct(hand['success'])} on {rooms} hand-made", "thesis: 1 of 50", link("generalisation"))]


def map_planner_row():
    """The map planner, a reference without learning, on the opened hand-made sets, beside the second
    final agent's seed 1 (experiments/generalisation/map-planner)."""
    folder = os.path.join(ROOT, "experiments", "generalisation", "map-planner")
    sets = [("episodes-second-hand-made-rooms", "final-second-hand-made-rooms", "rooms-second"),
            ("episodes-development-rooms", "final-second-development-rooms", "rooms")]
    ours, theirs = [], []
    for played, agent, label in sets:
        path = os.path.join(folder, played, "result.json")
        if not os.path.isfile(path):
            return []
        ours.append(f"{pct(load('generalisation', f'map-planner/{played}/result.json')['success_rate'])} {label}/")
        with open(os.path.join(ROOT, "experiments", "generalisation", "final-second", "episodes", f"{agent}.csv")) as f:
            rows = list(csv.DictReader(f))
        theirs.append(f"{pct(sum(r['outcome'] == 'success' for r in rows) / len(rows))}")
    return [("hand-made rooms (opened), depth map + shortest path, no learning", ", ".join(ours),
             "second final agent: " + ", ".join(theirs), link("generalisation"))]


def generalisation_peer_row():
    """The final agent beside SB3 on its own inputs, validation rooms (experiments/generalisation/peer)."""
    peers = []
    for folder, name in (("recurrent_ppo-s1", "RecurrentPPO"), ("dqn_her-s1", "DQN + HER")):
        path = os.path.join(ROOT, "experiments", "generalisation", "peer", folder, "result.json")
        if os.path.isfile(path):
            peers.append(f"{name} {pct(load('generalisation', f'peer/{folder}/result.json')['validation-rooms']['success_rate'])}")
    if not peers:
        return []
    final = next(c for c in load("generalisation", "final/results.json")["episode_sets"]
                 if c["name"] == "final" and c["set"] == "validation-rooms")
    return [("rooms never seen, first final agent beside SB3, same inputs",
             f"{pct(final['success'])} on 100 validation rooms", ", ".join(peers), link("generalisation"))]


def sb3_row():
    """hernav against SB3 DQN + HER, round 4 (experiments/sb3-comparison)."""
    path = os.path.join(ROOT, "experiments", "sb3-comparison", "compare_report.py")
    spec = importlib.util.spec_from_file_location("compare_report", path)
    report = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(report)
    files = [os.path.join(ROOT, "experiments", "sb3-comparison", "results", f)
             for f in ("compare_pca.json", "compare_pca456.json")]
    by_method = report.by_method_of(report.read_runs(files))
    peer, level, _ = report.best_peer_and_level(by_method)
    _, ratios = report.sooner(by_method, peer, level, 1)
    pooled = report.pooled_finals(by_method)
    (k1, n1, seeds), (k2, n2, _) = pooled["hernav"], pooled[peer]
    return [("learning beside Stable-Baselines3",
             f"{statistics.median(ratios):.1f}× sooner to the peer's final ({seeds} seeds); final {k1 / n1:.3f}",
             f"DQN + HER: final {k2 / n2:.3f}", link("sb3-comparison"))]


def throughput_row():
    """hernav.VectorEnv(64) live at 256² against MiniWorld (experiments/python-throughput)."""
    ratios = []
    for name in ("bench_python_culled.json", "bench_python_culled_b.json", "bench_python_culled_c.json"):
        cases = load("python-throughput", "results/" + name)["results"]
        ratios.append(next(c["vs_miniworld"] for c in cases if c["spec"] == "vector:256:live:64"))
    return [("steps/s, `VectorEnv(64)` live at 256²",
             ", ".join(f"{r:.1f}×" for r in ratios) + " MiniWorld (three runs)",
             "MiniWorld-OneRoom-v0", link("python-throughput"))]


def table():
    rows = (default_preset_rows() + fresh_clone_rows() + table_a4_rows() + unseen_rooms_row() +
            sealed_test_row("final", "final", "rooms never seen, first sealed test (compass + depth)") +
            sealed_test_row("final-second", "final-second",
                            "rooms never seen, second sealed test (camera 45° down)") +
            sealed_test_row("final-third", "final-way", "rooms never seen, third sealed test (+ the map's way)") +
            map_planner_row() + generalisation_peer_row() + sb3_row() + throughput_row())
    lines = ["| result | hernav | thesis or peer | study |", "|---|---|---|---|"]
    lines += [f"| {what} | {ours} | {theirs} | {study} |" for what, ours, theirs, study in rows]
    return "\n".join(lines)


def split_readme(text, path):
    if text.count(BEGIN) != 1 or text.count(END) != 1 or text.index(BEGIN) > text.index(END):
        sys.exit(f"readme_table: {path}: expected one '{BEGIN}' line and, after it, one '{END}' line")
    head, rest = text.split(BEGIN, 1)
    body, tail = rest.split(END, 1)
    return head, body, tail


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--check", action="store_true", help="exit 1 when the README's table is stale")
    group.add_argument("--print", action="store_true", help="print the table")
    parser.add_argument("--readme", default=README, help="the README to rewrite or check (default: the repository's)")
    args = parser.parse_args()
    made = table()
    if args.print:
        print(made)
        return
    with open(args.readme) as f:
        text = f.read()
    head, body, tail = split_readme(text, args.readme)
    if args.check:
        if body.strip() != made:
            sys.exit(f"readme_table: {args.readme}: the results table is not what experiments/ gives; "
                     "run scripts/readme_table.py to rewrite it")
        return
    with open(args.readme, "w") as f:
        f.write(head + BEGIN + "\n" + made + "\n" + END + tail)


if __name__ == "__main__":
    main()
