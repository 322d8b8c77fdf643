#!/usr/bin/python3
"""Success over the MuJoCo contact's time constant x damping ratio, from runs that draw the contact.

Usage: /usr/bin/python3 plot_contact.py OUT.png [--controller NAME] [--bins-tc N] [--bins-dr N] [--title T] RUNS...
  RUNS: runs.csv files, or folders holding one (a campaign) or scenarios with one each (a stress suite: every
  DIR/<scenario>/runs.csv); runs.csv's columns contact_timeconst and contact_dampratio (docs/experiment.md) place
  each run. Writes OUT.png (colour = success rate of CONTROLLER, default robust; text = successes / runs) and prints
  the same as a Markdown table (rows: time constant bins, columns: damping ratio bins) on stdout. The bins are
  equal in width over the runs' range (default 6 x 5).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def runs_files(paths):
    out = []
    for p in paths:
        if os.path.isfile(p):
            out.append(p)
        elif os.path.isfile(os.path.join(p, "runs.csv")):
            out.append(os.path.join(p, "runs.csv"))
        elif os.path.isdir(p):
            found = sorted(os.path.join(p, d, "runs.csv") for d in os.listdir(p)
                           if os.path.isfile(os.path.join(p, d, "runs.csv")))
            if not found:
                sys.exit(f"plot_contact.py: no runs.csv in {p} or its scenario folders")
            out += found
        else:
            sys.exit(f"plot_contact.py: {p}: no such file or folder")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--controller", default="robust")
    ap.add_argument("--bins-tc", type=int, default=6)
    ap.add_argument("--bins-dr", type=int, default=5)
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    rows = []
    for f in runs_files(a.runs):
        with open(f) as h:
            r = csv.DictReader(h)
            if "contact_timeconst" not in (r.fieldnames or []):
                sys.exit(f"plot_contact.py: {f}: no contact_timeconst column (a runs.csv of an older build?)")
            rows += [x for x in r if x["controller"] == a.controller]
    if not rows:
        sys.exit(f"plot_contact.py: no {a.controller} runs")
    tc = np.array([float(r["contact_timeconst"]) for r in rows])
    dr = np.array([float(r["contact_dampratio"]) for r in rows])
    ok = np.array([r["success"] == "1" for r in rows])
    if tc.max() == tc.min() or dr.max() == dr.min():
        sys.exit("plot_contact.py: the runs do not vary both the time constant and the damping ratio")
    te = np.linspace(tc.min(), tc.max(), a.bins_tc + 1)
    de = np.linspace(dr.min(), dr.max(), a.bins_dr + 1)
    ti = np.clip(np.digitize(tc, te) - 1, 0, a.bins_tc - 1)
    di = np.clip(np.digitize(dr, de) - 1, 0, a.bins_dr - 1)
    n = np.zeros((a.bins_tc, a.bins_dr))
    s = np.zeros_like(n)
    for i, j, k in zip(ti, di, ok):
        n[i, j] += 1
        s[i, j] += k
    rate = np.where(n > 0, s / np.maximum(n, 1), np.nan)
    fig, ax = plt.subplots(figsize=(7, 4.8))
    im = ax.pcolormesh(de, te * 1e3, rate, cmap="RdYlGn", vmin=0, vmax=1, shading="flat")
    for i in range(a.bins_tc):
        for j in range(a.bins_dr):
            if n[i, j] > 0:
                ax.text(0.5 * (de[j] + de[j + 1]), 0.5e3 * (te[i] + te[i + 1]), f"{int(s[i, j])}/{int(n[i, j])}",
                        ha="center", va="center", fontsize=8)
    fig.colorbar(im, ax=ax, label=f"{a.controller} success rate")
    ax.set_xlabel("contact damping ratio (solref[1])")
    ax.set_ylabel("contact time constant (solref[0], ms)")
    ax.set_title(a.title or f"{a.controller}: {int(ok.sum())}/{len(ok)} runs succeed", fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    head = "| time constant (ms) | " + " | ".join(f"{de[j]:.2f}-{de[j + 1]:.2f}" for j in range(a.bins_dr)) + " |"
    print(head)
    print("|---|" + "---|" * a.bins_dr)
    for i in range(a.bins_tc):
        cells = [f"{int(s[i, j])}/{int(n[i, j])}" if n[i, j] else "-" for j in range(a.bins_dr)]
        print(f"| {te[i] * 1e3:.1f}-{te[i + 1] * 1e3:.1f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
