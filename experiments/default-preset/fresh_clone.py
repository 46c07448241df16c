#!/usr/bin/env python3
"""Adds one fresh clone's whole `make demo` on a bare machine (bare_machine.sh) to results.json
beside this script, under "fresh_clones": the CPU, the revision, the seconds of the Debian
packages (make deps), of the rest (configure, the binary's build, the pipeline) and of the
pipeline alone, the autoencoder's PSNR, and the log, copied into results/.

    fresh_clone.py deps_ms=MS rest_ms=MS pipeline_s=S --revision R --log LOG [--summary ae_summary.json]

A measurement of the same CPU class, revision and day replaces its entry.
"""
import argparse
import datetime
import json
import os
import shutil

from summarise import RESULTS, cpu

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("times", nargs=3, help="deps_ms=MS rest_ms=MS pipeline_s=S")
    parser.add_argument("--revision", required=True)
    parser.add_argument("--log", required=True)
    parser.add_argument("--summary", help="the demo run's ae_summary.json")
    args = parser.parse_args()
    try:
        times = dict(t.split("=", 1) for t in args.times)
        deps, rest, pipeline = float(times["deps_ms"]) / 1e3, float(times["rest_ms"]) / 1e3, float(times["pipeline_s"])
    except (ValueError, KeyError):
        parser.error(f"times: expected deps_ms=MS rest_ms=MS pipeline_s=S, got {' '.join(args.times)}")
    model, isa = cpu()
    date = datetime.date.today().isoformat()
    log = f"bare-machine-make-demo-{date}-{isa.lower()}-{args.revision}.log"
    shutil.copyfile(args.log, os.path.join(HERE, "results", log))
    entry = {"cpu": isa, "cpu_model": model, "revision": args.revision, "date": date, "machine": "bare Debian 12",
             "make_demo_s": round(deps + rest, 1), "deps_s": round(deps, 1), "pipeline_s": pipeline,
             "build_s": round(rest - pipeline, 1), "log": f"results/{log}"}
    if args.summary:
        summary = json.load(open(args.summary))
        entry.update(validation_psnr_db=summary["validation_psnr_db"], test_psnr_db=summary["test_psnr_db"])
    results = json.load(open(RESULTS))
    key = (isa, args.revision, date)
    results["fresh_clones"] = [e for e in results.get("fresh_clones", [])
                               if (e["cpu"], e["revision"], e["date"]) != key] + [entry]
    with open(RESULTS, "w") as f:
        json.dump(results, f, indent=1)
        f.write("\n")
    print(f"fresh_clone: make demo {entry['make_demo_s']:.0f} s on a bare machine ({model}, {isa}): "
          f"packages {deps:.0f} s, build {entry['build_s']:.0f} s, pipeline {pipeline:.0f} s")


if __name__ == "__main__":
    main()
