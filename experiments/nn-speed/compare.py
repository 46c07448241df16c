#!/usr/bin/env python3
"""hernav's networks beside PyTorch in the same minutes: rounds that alternate `hernav bench nn`
and torch_reference.py (PyTorch fp32 and its bf16 autocast, each also in the channels_last memory
format with --torch ...-nhwc) on the same networks, 2 threads each, then the ratio of hernav's time
to the fastest of PyTorch's settings, per network, over the rounds' medians. The networks: table
A.3's autoencoder at 64², 128² and 256² and the default preset's at 64² (its linear path
included); the DRQN update of the thesis's head and of the default preset's.

    compare.py --python build/venv-sb3/bin/python [--hernav build/bin/hernav] [--rounds 3]
               [--precision auto] [--conv-library auto [eigen ...]]
               [--json experiments/nn-speed/results/NAME.json]

With several --conv-library values hernav runs once per library in each round: the first gives the
ratios, the others are timed beside it (keys "hernav/LIBRARY NETWORK").
    compare.py --table experiments/nn-speed/results/NAME.json   (the README's table of one file)
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from cpu_name import cpu_name  # noqa: E402 (the path just above)
REFERENCE = os.path.join(HERE, "torch_reference.py")


def hernav_bench(hernav, precision, library, default):
    """{network: seconds} from one `hernav bench nn --json`, and the precision and library it resolved."""
    args = [hernav, "-q", "bench", "nn", "--threads", "2", "--precision", precision, "--conv-library", library,
            "--json"]
    if default:
        args.insert(4, os.path.join(ROOT, "configs", "default.yaml"))
    out = json.loads(subprocess.run(args, capture_output=True, text=True, check=True).stdout.strip().splitlines()[-1])
    prefix = "default" if default else "thesis"
    times = {f"{prefix} ae {res}": s for res, s in out["ae_train_step_s"].items()}
    times[f"{prefix} drqn"] = out["drqn_update_ms"] / 1e3
    return times, out["precision"], out["conv_library"]


def torch_bench(python, what, bf16, extra):
    args = [python, REFERENCE, what, "--threads", "2"] + extra + (["--bf16"] if bf16 else [])
    text = subprocess.run(args, capture_output=True, text=True, check=True).stdout
    if what == "ae":
        return float(re.search(r"train step ([0-9.]+) s", text).group(1))
    return float(re.search(r"([0-9.]+) ms/update", text).group(1)) / 1e3


def one_round(args):
    times, resolved = {}, None
    for i, library in enumerate(args.conv_library):
        for default in (False, True):
            ours, precision, used = hernav_bench(args.hernav, args.precision, library, default)
            name = "hernav" if i == 0 else f"hernav/{used}"
            times.update({f"{name} {k}": v for k, v in ours.items()})
            if i == 0:
                resolved = (precision, used)
    for kind in args.torch:
        bf16, nhwc = kind.startswith("bf16"), kind.endswith("-nhwc")
        layout = ["--channels-last"] if nhwc else []
        for res in (64, 128, 256):
            times[f"torch {kind} thesis ae {res}"] = torch_bench(args.python, "ae", bf16, ["--res", str(res)] + layout)
        times[f"torch {kind} default ae 64"] = torch_bench(
            args.python, "ae", bf16, ["--preset", "default", "--res", "64"] + layout)
        if nhwc:  # the memory format is the autoencoder's; the DRQN has no images
            continue
        times[f"torch {kind} thesis drqn"] = torch_bench(args.python, "drqn", bf16, [])
        times[f"torch {kind} default drqn"] = torch_bench(
            args.python, "drqn", bf16, ["--preset", "default", "--components", "64", "--lstm", "64", "--fc", "128"])
    return times, resolved


def table(path):
    """A results file as the README's markdown table: medians over the rounds, seconds."""
    with open(path) as f:
        r = json.load(f)
    m = r["median_s"]
    kinds = r.get("torch_precisions", ["fp32", "bf16"])  # files from before the key timed these two
    library = r.get("conv_library", "eigen")  # files from before the key: hernav's own convolutions
    others = sorted({k.split(" ", 1)[0] for k in m if k.startswith("hernav/")})
    lines = [f"{r['cpu']}, {r['threads']} threads, hernav precision {r['precision']}"
             + (f" (convolutions on {library})" if r["precision"] == "fp32" else "")
             + f", {len(r['rounds'])} rounds (medians, seconds per step):", "",
             "| network | hernav | " + "".join(f"{o} | " for o in others)
             + " | ".join(f"PyTorch {k}" for k in kinds)
             + (" | hernav / the faster |" if len(kinds) <= 2 else " | hernav / the fastest |"),
             "|---|---|" + "---|" * (len(others) + len(kinds)) + "---|"]
    for net, ratio in r["ratio_to_faster_pytorch"].items():
        lines.append(f"| {net} | {m['hernav ' + net]:.4f} | " + "".join(f"{m[f'{o} {net}']:.4f} | " for o in others)
                     + " | ".join(f"{m[f'torch {k} {net}']:.4f}" if f"torch {k} {net}" in m else "–" for k in kinds)
                     + f" | **{ratio:.2f}×** |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--table", metavar="JSON", help="print a results file as the README's table, run nothing")
    parser.add_argument("--python", help="a Python with PyTorch")
    parser.add_argument("--hernav", default=os.path.join(ROOT, "build", "bin", "hernav"))
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--precision", default="auto")
    parser.add_argument("--conv-library", nargs="+", default=["auto"], choices=["auto", "eigen", "onednn"],
                        help="the library of hernav's fp32 convolutions; the first gives the ratios")
    parser.add_argument("--json")
    parser.add_argument("--torch", nargs="+", choices=["fp32", "bf16", "fp32-nhwc", "bf16-nhwc"],
                        default=["fp32", "bf16", "fp32-nhwc", "bf16-nhwc"],
                        help="PyTorch's settings to time: precision, and -nhwc for the autoencoder in "
                             "torch.channels_last (where the CPU has no bf16 instructions, autocast emulates it: "
                             "minutes per step at 256², so `--torch fp32 fp32-nhwc` leaves it out)")
    args = parser.parse_args()
    if args.table:
        print(table(args.table))
        return
    if not args.python:
        parser.error("--python: a Python with PyTorch is needed to run the comparison")
    rounds, resolved = [], None
    for r in range(args.rounds):
        times, resolved = one_round(args)
        rounds.append(times)
        print(f"round {r + 1}: " + ", ".join(f"{k} {v:.4f}" for k, v in times.items()), file=sys.stderr)
    median = {k: statistics.median(t[k] for t in rounds) for k in rounds[0]}
    networks = [k[len("hernav "):] for k in median if k.startswith("hernav ")]  # not "hernav/..."
    ratios = {}
    for net in networks:
        kinds = [kind for kind in args.torch if f"torch {kind} {net}" in median]
        best = min(median[f"torch {kind} {net}"] for kind in kinds)
        ratios[net] = median[f"hernav {net}"] / best
        print(f"{net}: hernav {median['hernav ' + net]:.4f} s, "
              + ", ".join(f"PyTorch {kind} {median[f'torch {kind} {net}']:.4f} s" for kind in kinds)
              + f": {ratios[net]:.2f}x the faster", file=sys.stderr)
    result = {"cpu": cpu_name(), "threads": 2, "precision": resolved[0], "conv_library": resolved[1],
              "torch_precisions": args.torch, "rounds": rounds,
              "median_s": median, "ratio_to_faster_pytorch": ratios}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
