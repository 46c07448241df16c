#!/usr/bin/env python3
"""Says how long each stage of the default pipeline will take on this CPU, before `make demo`
starts them: the median seconds of the runs measured on this CPU's class (AMX, AVX512-BF16,
AVX-512, AVX2) in experiments/default-preset/results.json. Prints nothing it cannot back."""
import importlib.util
import json
import os
import re
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RESULTS = os.path.join(HERE, "..", "experiments", "default-preset", "results.json")
STAGES = ("collect", "train-ae", "train", "eval")


def cpu_class():
    flags = set(re.search(r"^flags\s*:\s*(.+)$", open("/proc/cpuinfo").read(), re.M).group(1).split())
    for flag, name in (("amx_bf16", "AMX"), ("avx512_bf16", "AVX512-BF16"), ("avx512f", "AVX-512"), ("avx2", "AVX2")):
        if flag in flags:
            return name
    return "other"


def current_preset():
    """configs/default.yaml's digest, as the study's summarise.py takes it."""
    path = os.path.join(os.path.dirname(RESULTS), "summarise.py")
    spec = importlib.util.spec_from_file_location("summarise", path)
    summarise = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(summarise)
    return summarise.preset_digest()


def main():
    try:
        runs = json.load(open(RESULTS))["runs"]
        isa, preset = cpu_class(), current_preset()
    except (OSError, ValueError, KeyError, AttributeError):
        return
    timed = [r for r in runs if r["cpu"] == isa and r.get("preset") == preset and r.get("seconds")]
    if not timed:
        print(f"demo: no timing of this preset on this CPU class ({isa}) yet (experiments/default-preset/)")
        return
    parts = []
    for stage in STAGES:
        seconds = [r["seconds"][stage] for r in timed if stage in r["seconds"]]
        if seconds:
            parts.append(f"{stage} ~{statistics.median(seconds):.0f} s")
    total = statistics.median(r["pipeline_s"] for r in timed)
    models = sorted({r["cpu_model"] for r in timed})
    print(f"demo: on this CPU class ({isa}; measured on {', '.join(models)}, {len(timed)} runs): " + ", ".join(parts)
          + f"; about {total / 60:.0f} min in all")


if __name__ == "__main__":
    sys.exit(main())
