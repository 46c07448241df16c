#!/usr/bin/env python3
"""Adds one run of the default pipeline to results.json beside this script: the CPU it ran on
(model and ISA class), the precision the run resolved, the seed, the autoencoder's PSNR
(ae_summary.json), the greedy evaluation (eval-500.json, or the last line of `hernav eval --json`)
and the stages' seconds. A run of the same CPU, precision, seed and revision replaces its row.

    summarise.py RUN [collect=S train-ae=S train=S eval=S] [--revision R]
    summarise.py --table [--preset DIGEST]   (the README's table of a preset's rows; run nothing)

Without the stages' seconds (a run on a busy machine) the row gives no time. The revision is the
source tree's (git HEAD) unless --revision names the one the binary was built from.
"""
import argparse
import datetime
import hashlib
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from cpu_name import cpu_name  # noqa: E402 (the path just above)
RESULTS = os.path.join(HERE, "results.json")
PRESET = os.path.join(HERE, "..", "..", "configs", "default.yaml")


def preset_digest(path=PRESET):
    """A digest of the preset's keys and values, its comments left out: a row measured with
    another preset has another digest (scripts/demo_plan.py and the README's table use only the
    current preset's rows)."""
    lines = []
    for line in open(path):
        line = re.sub(r"(^|\s)#.*$", "", line).rstrip()
        if line:
            lines.append(line)
    return hashlib.sha256("\n".join(lines).encode()).hexdigest()[:12]


def latest_revision(runs):
    """Of one machine's runs, in the order they were added, those of the revision measured last:
    the figures of the code as it is, not a mix of revisions (scripts/demo_plan.py, the README)."""
    return [r for r in runs if r["revision"] == runs[-1]["revision"]] if runs else []


def cpu():
    """The CPU's model name and the ISA class the presets are measured per (AMX, AVX512-BF16, AVX-512, AVX2)."""
    info = open("/proc/cpuinfo").read()
    model = cpu_name(info)
    flags = set(re.search(r"^flags\s*:\s*(.+)$", info, re.M).group(1).split())
    for flag, name in (("amx_bf16", "AMX"), ("avx512_bf16", "AVX512-BF16"), ("avx512f", "AVX-512"), ("avx2", "AVX2")):
        if flag in flags:
            return model, name
    return model, "other"


def table(preset):
    """The rows of one preset as the README's markdown table."""
    runs = [r for r in json.load(open(RESULTS))["runs"] if r["preset"] == preset]
    lines = ["| CPU (class) | precision | revision | seed | PSNR train / held-out / unseen rooms | greedy success "
             "(500 episodes) | SPL | collect / train-ae / train / eval | pipeline |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in runs:
        arithmetic = r["precision"] + (" on oneDNN" if r.get("conv_library") == "onednn" else "")
        low, high = r["success_ci95"]
        sec = r.get("seconds") or {}
        stages = " / ".join(f"{sec[k]:.0f}" for k in ("collect", "train-ae", "train", "eval")) + " s" if sec else "-"
        lines.append(f"| {r['cpu_model']} ({r['cpu']}) | {arithmetic} | {r['revision']} | {r['seed']} | {r['train_psnr_db']:.1f} / "
                     f"{r['validation_psnr_db']:.1f} / {r['test_psnr_db']:.1f} dB | {100 * r['success_rate']:.1f} % "
                     f"({100 * low:.1f}–{100 * high:.1f}) | {r['spl']:.2f} | {stages} | "
                     + (f"{r['pipeline_s']:.0f} s |" if r.get("pipeline_s") else "- |"))
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    if "--table" in os.sys.argv:
        parser.add_argument("--table", action="store_true")
        parser.add_argument("--preset")
        args = parser.parse_args()
        print(table(args.preset or preset_digest()))
        return
    parser.add_argument("run")
    parser.add_argument("seconds", nargs="*", help="STAGE=SECONDS of each stage")
    parser.add_argument("--revision")
    parser.add_argument("--preset", help="the preset's digest (default: configs/default.yaml's now)")
    parser.add_argument("--date", help="the day it ran (default: today)")
    args = parser.parse_args()
    run = args.run
    seconds = {k: round(float(v), 1) for k, v in (a.split("=", 1) for a in args.seconds)}
    summary = json.load(open(os.path.join(run, "ae_summary.json")))
    evaluation = json.loads(open(os.path.join(run, "eval-500.json")).read().strip().splitlines()[-1])
    resolved = open(os.path.join(run, "config.resolved.yaml")).read()
    precision = re.search(r"^precision: (\w+)", resolved, re.M).group(1)
    library = re.search(r"^conv_library: (\w+)", resolved, re.M)  # runs before it was a key: eigen
    revision = args.revision or subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"],
                                               capture_output=True, text=True).stdout.strip()
    model, isa = cpu()
    seed = int(re.search(r"^seed: (\d+)", resolved, re.M).group(1))
    row = {"cpu": isa, "cpu_model": model, "precision": precision,
           "conv_library": library.group(1) if library else "eigen", "seed": seed, "revision": revision,
           "preset": args.preset or preset_digest(), "date": args.date or datetime.date.today().isoformat(),
           "train_psnr_db": summary["train_psnr_db"], "validation_psnr_db": summary["validation_psnr_db"],
           "test_psnr_db": summary["test_psnr_db"], "episodes": evaluation["episodes"],
           "success_rate": evaluation["success_rate"], "success_ci95": evaluation["success_rate_ci95"],
           "spl": evaluation["spl"], "collision_rate": evaluation["collision_rate"], "seconds": seconds,
           "pipeline_s": round(sum(seconds.values()), 1) if seconds else None}
    results = json.load(open(RESULTS)) if os.path.exists(RESULTS) else {"runs": []}
    key = ("cpu", "precision", "seed", "revision", "preset")
    results["runs"] = [r for r in results["runs"] if tuple(r[k] for k in key) != tuple(row[k] for k in key)] + [row]
    with open(RESULTS, "w") as f:
        json.dump(results, f, indent=1)
        f.write("\n")
    print(json.dumps(row))


if __name__ == "__main__":
    main()
