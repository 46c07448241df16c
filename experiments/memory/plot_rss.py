#!/usr/bin/env python3
"""Draws rss.png from the RSS samples of the long runs in this folder
({train_ae,train}_{1500,15000}.csv, written by rss.sh beside this script). Reads and writes next
to this script, wherever it is run from. Needs matplotlib (the Python environment of
scripts/python-env.sh has it)."""
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = pathlib.Path(__file__).resolve().parent
fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
for ax, stage, unit in [(axes[0], "train_ae", "train-ae"), (axes[1], "train", "train")]:
    for n, colour in [(1500, "tab:orange"), (15000, "tab:blue")]:
        with open(here / f"{stage}_{n}.csv") as f:
            rows = list(csv.DictReader(f))
        ax.plot([float(r["seconds"]) for r in rows], [float(r["rss_mb"]) for r in rows], color=colour,
                label=f"{n:,} {'iterations' if stage == 'train_ae' else 'episodes'}")
    ax.set_title(f"hernav {unit}, default preset, one thread")
    ax.set_xlabel("seconds"); ax.set_ylabel("RSS (MB)"); ax.set_ylim(0, 450); ax.grid(alpha=0.3); ax.legend(loc="lower right")
axes[1].annotate("replay full (200,000 transitions, episode 8,192)", xy=(438, 281), xytext=(150, 380),
                 arrowprops=dict(arrowstyle="->"), fontsize=8)
fig.tight_layout()
fig.savefig(here / "rss.png", dpi=90)
