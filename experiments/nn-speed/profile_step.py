#!/usr/bin/env python3
"""Where the autoencoder's step spends its time on oneDNN: runs `hernav bench nn` once with
ONEDNN_VERBOSE=1 and sums oneDNN's own execution times per primitive kind and pass, then per
convolution (pass and shape) with its rate in GFLOP/s. The totals include bench nn's forward-only
runs beside its training steps; the rates do not depend on that.

    profile_step.py [--hernav build/bin/hernav] [--config configs/default.yaml] [--top 20]
                    [--conv-library onednn] [--precision fp32]
"""
import argparse
import collections
import os
import re
import subprocess
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from cpu_name import cpu_name  # noqa: E402 (the path just above)


def executions(lines):
    """(primitive kind, pass, implementation, problem, milliseconds) of each verbose exec line."""
    for line in lines:
        f = line.strip().split(",")
        if len(f) > 6 and f[0] in ("onednn_verbose", "dnnl_verbose") and f[1] == "exec":
            yield f[3], f[5], f[4], f[-2], float(f[-1])


def convolution_flop(problem):
    d = dict(re.findall(r"([a-z]+)(\d+)", problem))  # mb32_ic16oc16_ih64oh64kh3sh1dh0ph1_iw64...
    return 2 * int(d["mb"]) * int(d["ic"]) * int(d["oc"]) * int(d["kh"]) * int(d["kw"]) * int(d["oh"]) * int(d["ow"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--hernav", default=os.path.join(ROOT, "build", "bin", "hernav"))
    parser.add_argument("--config", default=os.path.join(ROOT, "configs", "default.yaml"))
    parser.add_argument("--conv-library", default="onednn")
    parser.add_argument("--precision", default="fp32")
    parser.add_argument("--top", type=int, default=20)
    args = parser.parse_args()
    command = [args.hernav, "-q", "bench", "nn", args.config, "--threads", "2", "--precision", args.precision,
               "--conv-library", args.conv_library, "--json"]
    run = subprocess.run(command, capture_output=True, text=True, env=dict(os.environ, ONEDNN_VERBOSE="1"))
    if run.returncode != 0:
        sys.exit(f"profile_step: {' '.join(command)} failed: {run.stderr.strip().splitlines()[-1:]}")
    lines = run.stdout.splitlines()
    by_pass, count = collections.defaultdict(float), collections.Counter()
    by_layer, layer_count = collections.defaultdict(float), collections.Counter()
    for kind, prop, impl, problem, ms in executions(lines):
        by_pass[(kind, prop, impl)] += ms
        count[(kind, prop, impl)] += 1
        if kind == "convolution":
            by_layer[(prop, problem)] += ms
            layer_count[(prop, problem)] += 1
    total = sum(by_pass.values())
    if not total:
        sys.exit("profile_step: no oneDNN execution in the output (is conv_library onednn and oneDNN verbose?)")
    shown = [os.path.relpath(c, ROOT) if os.path.isabs(c) else c for c in command]
    print(f"# ONEDNN_VERBOSE=1 {' '.join(shown)}  ({cpu_name()})")
    print(f"# bench nn: {next((l for l in reversed(lines) if l.startswith('{')), '?')}")
    print(f"oneDNN executions: {sum(count.values())}, {total:.1f} ms")
    print("\n## per primitive and pass")
    for key, ms in sorted(by_pass.items(), key=lambda kv: -kv[1]):
        print(f"{ms:8.1f} ms {100 * ms / total:5.1f} % {count[key]:5d} x  {' '.join(key)}")
    print(f"\n## the {args.top} costliest convolutions (pass, problem), their rate")
    for (prop, problem), ms in sorted(by_layer.items(), key=lambda kv: -kv[1])[:args.top]:
        n = layer_count[(prop, problem)]
        rate = convolution_flop(problem) * n / (ms * 1e-3) / 1e9
        print(f"{ms:8.1f} ms {100 * ms / total:5.1f} % {n:4d} x {rate:6.1f} GFLOP/s  {prop:17s} {problem}")


if __name__ == "__main__":
    main()
