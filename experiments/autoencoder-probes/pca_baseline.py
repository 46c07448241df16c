#!/usr/bin/env python3
"""The best linear code of a hernav dataset's frames: PCA fitted on frames of train.frames, and the
PSNR its k-number codes reconstruct train.frames and test.frames with (experiments/autoencoder-probes/README.md,
"What limits the convolutional model"). A yardstick for the autoencoder: with k = ae.model.latent it is what a linear
encoder and decoder alone can reach.

    experiments/autoencoder-probes/pca_baseline.py DATASET [--components 32,128,256,512,1024] [--fit 8000] [--frames 2000]

PSNR as in ae_summary.json: pixels in [0, 1], the reconstruction clipped, 10 log10(1 / MSE) over
every pixel and channel of the first --frames frames of each split. Needs numpy.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from probe_ae_torch import read_pixels  # noqa: E402  (the frame file reader beside this script; imports torch too)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dataset", help="a hernav dataset folder (train.frames, test.frames)")
    ap.add_argument("--components", default="32,128,256,512,1024", help="code sizes k, comma-separated")
    ap.add_argument("--fit", type=int, default=8000, help="training frames the components are fitted on")
    ap.add_argument("--frames", type=int, default=2000, help="frames of each split measured")
    a = ap.parse_args()
    splits = {}
    for name in ("train", "test"):
        path = os.path.join(a.dataset, f"{name}.frames")
        if name == "test" and not os.path.isfile(path):
            path = os.path.join(a.dataset, "val.frames")  # the test split's older name
        if not os.path.isfile(path):
            ap.error(f"{a.dataset}: no {name}.frames (run hernav collect)")
        pixels = read_pixels(path)
        splits[name] = pixels.reshape(len(pixels), -1).astype(np.float32) / 255
    train = splits["train"]
    mean = train.mean(0)
    fit = np.random.default_rng(0).choice(len(train), min(len(train), a.fit), replace=False)
    _, _, basis = np.linalg.svd(train[fit] - mean, full_matrices=False)
    for k in (int(c) for c in a.components.split(",")):
        row = [f"PCA {k:5d}:"]
        for name, frames in splits.items():
            frames = frames[:a.frames]
            codes = (frames - mean) @ basis[:k].T
            reconstruction = np.clip(codes @ basis[:k] + mean, 0, 1)
            row.append(f"{name} {10 * np.log10(1 / np.mean((reconstruction - frames) ** 2)):.2f} dB")
        print("  ".join(row))


if __name__ == "__main__":
    main()
