#!/usr/bin/env python3
"""Copies a finished run's agent into a shipped model folder (models/general/): the agent's and
the encoder's checkpoints, its config with every path made relative to the folder (or cleared),
and shipped.json, which says where it came from and makes `hernav eval` write its reports
elsewhere. Usage, from the repository root:

    python3 experiments/generalisation/ship.py RUN_FOLDER models/general
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HERNAV = os.path.join(ROOT, "build", "bin", "hernav")
LIMIT_MB = 40


def crc32(path):
    with open(path, "rb") as f:
        return "%08x" % (zlib.crc32(f.read()) & 0xFFFFFFFF)


def shipped_config(run, out):
    """The run's config without its machine's paths: the encoder is the folder's ae_best.ckpt, no
    code cache, no dataset, and the bundled living room as the default scene."""
    living_room = os.path.join(ROOT, "scenes", "living_room", "scene.yaml")  # made relative below
    text = subprocess.run(
        [HERNAV, "-q", "config", "show", os.path.join(run, "config.resolved.yaml"),
         "--set", "rl.train.encoder=", "--set", "rl.train.latent_cache=", "--set", "dataset.path=",
         "--set", "rl.eval.scenes=[]", "--set", "sim.scenes=[%s]" % living_room,
         "--set", "run_dir=%s" % os.path.relpath(out, ROOT)],
        check=True, capture_output=True, text=True).stdout
    lines = []
    for line in text.splitlines():
        # The living room comes back absolute: relative to the folder, so that a clone anywhere works.
        line = line.replace(os.path.join(ROOT, "scenes"), os.path.relpath(os.path.join(ROOT, "scenes"), out))
        if ROOT in line or "/tmp/" in line:
            sys.exit("ship: the shipped config would name a path of this machine: " + line.strip())
        lines.append(line)
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", help="a finished run folder (agent_latest.ckpt, config.resolved.yaml, result.json)")
    parser.add_argument("out", help="the shipped folder, e.g. models/general")
    args = parser.parse_args()
    run, out = os.path.abspath(args.run), os.path.abspath(args.out)
    result_file = os.path.join(run, "result.json")
    if not os.path.isfile(result_file):
        sys.exit("ship: %s: no result.json, so not a finished experiment run" % run)
    with open(result_file) as f:
        result = json.load(f)
    with open(os.path.join(run, "config.resolved.yaml")) as f:
        encoder = next(l.split(":", 1)[1].split("#")[0].strip() for l in f if l.strip().startswith("encoder:"))
    encoder = encoder or os.path.join(run, "ae_best.ckpt")
    os.makedirs(out, exist_ok=True)
    shutil.copyfile(os.path.join(run, "agent_latest.ckpt"), os.path.join(out, "agent_latest.ckpt"))
    shutil.copyfile(encoder, os.path.join(out, "ae_best.ckpt"))
    with open(os.path.join(out, "config.resolved.yaml"), "w") as f:
        f.write(shipped_config(run, out))
    files = {name: crc32(os.path.join(out, name)) for name in ("agent_latest.ckpt", "ae_best.ckpt", "config.resolved.yaml")}
    size_mb = sum(os.path.getsize(os.path.join(out, n)) for n in files) / 1e6
    if size_mb > LIMIT_MB:
        sys.exit("ship: %.1f MB, over the %d MB a shipped model may take" % (size_mb, LIMIT_MB))
    shipped = {"from_run": os.path.relpath(run, ROOT), "revision": result.get("revision", ""),
               "evaluations": result.get("evals", {}), "train_seconds": result.get("seconds"), "files_crc32": files, "size_mb": round(size_mb, 1)}
    with open(os.path.join(out, "shipped.json"), "w") as f:
        json.dump(shipped, f, indent=2)
        f.write("\n")
    print("ship: %s -> %s (%.1f MB)" % (os.path.relpath(run, ROOT), os.path.relpath(out, ROOT), size_mb))


if __name__ == "__main__":
    main()
