#!/usr/bin/env python3
"""The study README's tables, from the experiments' own results files: the screen's
(results.json, from config.yaml) and the final experiment's (final/results.json, from final.yaml).
Prints them; with --write, puts them between the README's markers instead.
Usage: python3 experiments/generalisation/tables.py [--write]"""
import json
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def load(path):
    with open(path) as f:
        return json.load(f)


def pct_ci(cell, key="success"):
    low, high = cell[key + "_ci95"]
    return f"{100 * cell[key]:.1f} % [{100 * low:.1f}, {100 * high:.1f}]"


def pct(x):
    return f"{100 * x:.1f} %"


def cells(results, episode_set):
    return {c["name"]: c for c in results.get("episode_sets", []) if c["set"] == episode_set}


def cost(results, name):
    """Frames (training steps) and CPU-hours (one thread per run) of a configuration's runs."""
    config = next(c for c in results["configs"] if c["name"] == name)
    runs = config["runs"]
    frames = sum(r["train_steps"] for r in runs) / len(runs)
    hours = sum(r["seconds"] for r in runs) / len(runs) / 3600
    return f"{frames / 1e6:.2f} M", f"{hours:.2f}"


def validation_table(screen, final):
    rows = [("baseline", screen), ("compass", screen), ("depth", screen), ("compass-depth", screen),
            ("collision-ends-5", screen), ("collision-ends-1", screen), ("collision-ends-10", screen),
            ("collision-costs-5", screen), ("epsilon-half", screen), ("geodesic", screen), ("full", screen),
            ("full-depth", screen), ("full-minus-compass", screen), ("full-minus-collision-rule", screen),
            ("full-minus-epsilon", screen), ("blind", screen), ("oracle", screen)]
    if final:
        rows.insert(4, ("final", final))
    out = ["| configuration | seeds | success (a collision fails) | success (collisions not fatal) | SPL | "
           "collisions | time-outs | bundled rooms: success | Δ success to baseline | frames | CPU-hours |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, results in rows:
        v = cells(results, "validation-rooms").get(name)
        if v is None:
            continue
        b = cells(results, "bundled-rooms").get(name)
        delta = "–"
        if "success_difference" in v and v.get("difference_to", "").startswith("baseline"):
            low, high = v["success_difference_ci95"]
            delta = f"{100 * v['success_difference']:+.1f} [{100 * low:+.1f}, {100 * high:+.1f}]"
        frames, hours = cost(results, name)
        label = f"**{name}** (300 rooms)" if results is final else name
        out.append(f"| {label} | {len(v['seeds'])} | {pct_ci(v)} | {pct_ci(v, 'success_collisions_not_fatal')} | "
                   f"{v['spl']:.2f} | {pct(v['collision_rate'])} | {pct(v['timeout_rate'])} | "
                   f"{pct(b['success']) if b else '–'} | {delta} | {frames} | {hours} |")
    return "\n".join(out)


def test_table(final):
    out = ["| agent | set | episodes | success (a collision fails) | success (collisions not fatal) | SPL | "
           "collisions | time-outs |", "|---|---|---|---|---|---|---|---|"]
    for c in final.get("episode_sets", []):
        if not c["final"]:
            continue
        out.append(f"| {c['name']} | {c['set']} | {c['episodes']} | {pct_ci(c)} | "
                   f"{pct_ci(c, 'success_collisions_not_fatal')} | {c['spl']:.2f} | {pct(c['collision_rate'])} | "
                   f"{pct(c['timeout_rate'])} |")
    return "\n".join(out)


def study_hours(*results):
    """CPU-hours of the runs (one thread each), from each experiment's run times."""
    return sum(sum(r["seconds"] for c in res["configs"] for r in c["runs"]) for res in results if res) / 3600


def main():
    screen = load(os.path.join(HERE, "results.json"))
    final_file = os.path.join(HERE, "final", "results.json")
    final = load(final_file) if os.path.isfile(final_file) else None
    tables = {"validation": validation_table(screen, final) + f"\n\nCPU-hours of the study's runs: "
                            f"{study_hours(screen, final):.1f} (one thread per run; the shared stages, the "
                            "autoencoder and the rooms, come on top).",
              "test": test_table(final) if final else "(not opened)"}
    if "--write" not in sys.argv[1:]:
        for name, text in tables.items():
            print(f"{name}:\n{text}\n")
        return
    readme = os.path.join(HERE, "README.md")
    with open(readme) as f:
        text = f.read()
    for name, table in tables.items():
        begin, end = f"<!-- {name} table: made by tables.py; do not edit by hand -->", f"<!-- end of {name} table -->"
        if begin not in text or end not in text:
            sys.exit(f"tables.py: {readme} has no {name} table markers")
        text = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: begin + "\n" + table + "\n" + end, text,
                      flags=re.S)
    with open(readme, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
