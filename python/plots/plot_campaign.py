#!/usr/bin/python3
"""Figure of an `rcbf campaign`: outcome of every run over (load, mean step length), one panel per controller.

Usage: /usr/bin/python3 plot_campaign.py DIR   (DIR holds runs.csv, summary.json; writes fig_campaign.png)
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    with open(os.path.join(d, "runs.csv")) as f:
        runs = list(csv.DictReader(f))
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    names = sorted({r["controller"] for r in runs})
    fig, axs = plt.subplots(1, len(names), figsize=(5 * len(names), 4), squeeze=False, sharey=True)
    reasons = sorted({r["reason"] for r in runs if r["success"] == "0"})
    markers = dict(zip(reasons, "xs^Dv<>P*h"))
    for ax, name in zip(axs[0], names):
        rs = [r for r in runs if r["controller"] == name]
        ok = [r for r in rs if r["success"] == "1"]
        ax.scatter([float(r["load"]) for r in ok], [float(r["mean_step"]) for r in ok], c="tab:green", s=18,
                   label=f"success ({len(ok)})")
        for reason in reasons:
            bad = [r for r in rs if r["success"] == "0" and r["reason"] == reason]
            if bad:
                ax.scatter([float(r["load"]) for r in bad], [float(r["mean_step"]) for r in bad], c="tab:red",
                           marker=markers[reason], s=22, label=f"{reason} ({len(bad)})")
        rate = summary["controllers"][name]["success_rate"]
        ax.set_title(f"{name}: {100 * rate:.0f} % success")
        ax.set_xlabel("load (kg)")
        ax.legend(fontsize=7, loc="best")
    axs[0][0].set_ylabel("mean step length (m)")
    fig.suptitle(f"{summary['runs']} runs, seed {summary['seed']}")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig_campaign.png"), dpi=150)
    plt.close(fig)


if __name__ == "__main__":
    main()
