#!/usr/bin/env python3
"""The autoencoder's PSNR over its iterations from a zero start and from PCA (the closed-form
start, ae.train.linear_start: pca), both on the default preset's schedule: linear_start.png
from the two runs' ae_loss.csv (results/curve-zero.csv, results/curve-pca.csv). Needs matplotlib.

    plot_linear_start.py [--zero results/curve-zero.csv] [--pca results/curve-pca.csv] [-o linear_start.png]
"""
import argparse
import csv
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def curve(path):
    """(iterations, held-out PSNR, unseen-room PSNR) of an ae_loss.csv, where evaluated."""
    rows = [r for r in csv.DictReader(open(path)) if r.get("test_psnr_db")]
    return ([int(r["iteration"]) for r in rows], [float(r["validation_psnr_db"]) for r in rows],
            [float(r["test_psnr_db"]) for r in rows])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--zero", default=os.path.join(HERE, "results", "curve-zero.csv"))
    parser.add_argument("--pca", default=os.path.join(HERE, "results", "curve-pca.csv"))
    parser.add_argument("-o", "--output", default=os.path.join(HERE, "linear_start.png"))
    args = parser.parse_args()
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for path, label, colour in ((args.pca, "PCA start", "C0"), (args.zero, "zero start", "C3")):
        it, held_out, unseen = curve(path)
        ax.plot(it, held_out, color=colour, label=f"{label}: held-out frames of the training rooms")
        ax.plot(it, unseen, color=colour, linestyle="--", label=f"{label}: rooms never seen")
    ax.axhline(26.0, color="grey", linewidth=0.8)
    ax.set_xlabel("iteration (the default preset's cosine schedule)")
    ax.set_ylabel("PSNR, dB")
    ax.set_ylim(bottom=18)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)


if __name__ == "__main__":
    main()
