#!/usr/bin/env python3
"""Says how long each stage of the default pipeline will take on this CPU, before `make demo`
starts them: the median seconds of the runs measured on this CPU (its model name) in
experiments/default-preset/results.json, or, where this model has none, on its class (AMX,
AVX512-BF16, AVX-512, AVX2) with the spread between the class's machines; of each machine, the
runs of the revision it measured last. With --build, how long the binary's clean build took in
the bare-machine runs (fresh_clones), the same way; make demo says it before it builds. Prints
nothing it cannot back."""
import argparse
import importlib.util
import json
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "..", "experiments", "default-preset", "results.json")
STAGES = ("collect", "train-ae", "train", "eval")


def summarise():
    """The study's summarise.py: how it names the CPU and digests the preset."""
    path = os.path.join(os.path.dirname(RESULTS), "summarise.py")
    spec = importlib.util.spec_from_file_location("summarise", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def runs_of(rows):
    return f"{len(rows)} run" + ("" if len(rows) == 1 else "s")


def latest_per_model(rows, latest_revision):
    """Each CPU model's rows of the revision it measured last, by model name, in name order."""
    models = sorted({r["cpu_model"] for r in rows})
    return {m: latest_revision([r for r in rows if r["cpu_model"] == m]) for m in models}


def build_line(clones, model, isa, latest_revision):
    """The line make demo prints before it builds: the clean build's seconds in the bare-machine
    runs of this CPU model (its last measured revision), else of its class's machines."""
    timed = [c for c in clones if c["cpu"] == isa and c.get("build_s")]
    if not timed:
        return f"demo: building the binary (no clean build timed on this CPU class, {isa}, yet)"
    latest = latest_per_model(timed, latest_revision)
    mine = latest.get(model, [])
    if mine:
        seconds = statistics.median(c["build_s"] for c in mine)
        where = f"this CPU ({model}, {isa}; {runs_of(mine)} on a bare machine)"
        took = f"~{seconds:.0f} s"
    else:
        medians = [statistics.median(c["build_s"] for c in rows) for rows in latest.values()]
        low, high = round(min(medians)), round(max(medians))
        where = f"this CPU class ({isa}; measured on {', '.join(latest)})"
        took = f"~{low} s" if low == high else f"{low}–{high} s"
    return f"demo: building the binary; a clean build took {took} on {where}, less with a build folder made before"


def main():
    parser = argparse.ArgumentParser(description="How long make demo's stages take on this CPU (results.json).")
    parser.add_argument("--build", action="store_true", help="the binary's clean build instead of the pipeline")
    args = parser.parse_args()
    try:
        results = json.load(open(RESULTS))
        runs = results["runs"]
        study = summarise()
        (model, isa), preset = study.cpu(), study.preset_digest()
    except (OSError, ValueError, KeyError, AttributeError):
        return
    if args.build:
        print(build_line(results.get("fresh_clones", []), model, isa, study.latest_revision))
        return
    timed = [r for r in runs if r["cpu"] == isa and r.get("preset") == preset and r.get("seconds")]
    if not timed:
        print(f"demo: no timing of this preset on this CPU class ({isa}) yet (experiments/default-preset/)")
        return
    latest = latest_per_model(timed, study.latest_revision)
    mine = latest.get(model, [])
    basis = mine or [r for rows in latest.values() for r in rows]
    parts = []
    for stage in STAGES:
        seconds = [r["seconds"][stage] for r in basis if stage in r["seconds"]]
        if seconds:
            parts.append(f"{stage} ~{statistics.median(seconds):.0f} s")
    if mine:
        total = statistics.median(r["pipeline_s"] for r in mine)
        print(f"demo: on this CPU ({model}, {isa}; {runs_of(mine)}): " + ", ".join(parts)
              + f"; about {total / 60:.0f} min in all")
        return
    # Machines of one class differ by up to 2x: give the range of their medians.
    totals = [statistics.median(r["pipeline_s"] for r in rows) / 60 for rows in latest.values()]
    low, high = round(min(totals)), round(max(totals))
    minutes = f"{low}" if low == high else f"{low}–{high}"
    print(f"demo: on this CPU class ({isa}; measured on {', '.join(latest)}, {runs_of(basis)}): " + ", ".join(parts)
          + f"; about {minutes} min in all")


if __name__ == "__main__":
    sys.exit(main())
