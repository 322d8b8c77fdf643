#!/usr/bin/python3
"""Figure of an `rcbf campaign`: outcome of every run over (load, mean step length), one panel per controller,
titled with the success rate and its 95 % Wilson interval (summary.json `wilson95`), which a bar at the panel's
right edge also shows on a 0-100 % scale.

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
        c = summary["controllers"][name]
        rate = c["success_rate"]
        lo, hi = c.get("wilson95", [rate, rate])
        ax.set_title(f"{name}: {100 * rate:.0f} % success (95 % CI {100 * lo:.1f}-{100 * hi:.1f} %)")
        # The interval on its own 0-100 % axis at the panel's right edge.
        bar = ax.inset_axes([1.01, 0.0, 0.03, 1.0])
        bar.set_ylim(0, 100)
        bar.set_xlim(-1, 1)
        bar.fill_between([-1, 1], 100 * lo, 100 * hi, color="tab:blue", alpha=0.35, linewidth=0)
        bar.plot([-1, 1], [100 * rate] * 2, color="tab:blue", linewidth=2)
        bar.set_xticks([])
        bar.yaxis.tick_right()
        bar.tick_params(labelsize=6)
        ax.set_xlabel("load (kg)")
        ax.legend(fontsize=7, loc="best")
    axs[0][0].set_ylabel("mean step length (m)")
    shard = summary.get("shard")
    head = f"{summary['runs']} runs" if not shard else \
        f"shard {shard['index']}/{shard['count']} of {summary['runs']} runs ({len(runs) // len(names)} here)"
    fig.suptitle(f"{head}, seed {summary['seed']}; success rate with its 95 % Wilson interval (bar, %)")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig_campaign.png"), dpi=150)
    plt.close(fig)


if __name__ == "__main__":
    main()
