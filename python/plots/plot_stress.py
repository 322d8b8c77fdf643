#!/usr/bin/python3
"""Heatmap of an `rcbf stress` suite: robust success over load mass x load position.

Usage: /usr/bin/python3 plot_stress.py DIR [CONTROLLER]
  DIR holds stress.json and DIR/<scenario>/runs.csv; writes DIR/fig_stress_heatmap.png. The runs of the
  scenarios that vary both the load mass and its position are binned (all scenarios if none does): 2.5 kg x
  0.09 m bins, colour = success rate, text = successes / runs.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    d = sys.argv[1]
    controller = sys.argv[2] if len(sys.argv) == 3 else "robust"
    with open(os.path.join(d, "stress.json")) as f:
        stress = json.load(f)
    both = []
    for name in stress["order"]:
        load = stress["scenarios"][name]["config"]["load"]
        if load["max"] > load["min"] and "position_max" in load:
            both.append(name)
    used = both or list(stress["order"])
    runs = []
    for name in used:
        with open(os.path.join(d, name, "runs.csv")) as f:
            runs += [r for r in csv.DictReader(f) if r["controller"] == controller]
    if not runs:
        sys.exit(f"plot_stress.py: no {controller} runs in {d}")
    m = np.array([float(r["load"]) for r in runs])
    p = np.array([float(r["load_position"]) for r in runs])
    ok = np.array([r["success"] == "1" for r in runs])
    m_edges = np.arange(0.0, max(20.0, m.max()) + 2.5, 2.5)
    p_edges = np.linspace(0.0, 0.63, 8)
    n = np.zeros((len(p_edges) - 1, len(m_edges) - 1))
    s = np.zeros_like(n)
    mi = np.clip(np.digitize(m, m_edges) - 1, 0, len(m_edges) - 2)
    pi = np.clip(np.digitize(p, p_edges) - 1, 0, len(p_edges) - 2)
    for a, b, k in zip(pi, mi, ok):
        n[a, b] += 1
        s[a, b] += k
    rate = np.where(n > 0, s / np.maximum(n, 1), np.nan)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    im = ax.pcolormesh(m_edges, p_edges, rate, cmap="RdYlGn", vmin=0, vmax=1, shading="flat")
    for a in range(n.shape[0]):
        for b in range(n.shape[1]):
            if n[a, b] > 0:
                ax.text(0.5 * (m_edges[b] + m_edges[b + 1]), 0.5 * (p_edges[a] + p_edges[a + 1]),
                        f"{int(s[a, b])}/{int(n[a, b])}", ha="center", va="center", fontsize=7)
    fig.colorbar(im, ax=ax, label=f"{controller} success rate")
    ax.set_xlabel("load mass (kg)")
    ax.set_ylabel("load position from the hip (m)")
    ax.set_title(f"{controller}: {int(ok.sum())}/{len(ok)} over scenarios {', '.join(used)}\n"
                 f"({stress['runs']} runs each, seed {stress['seed']})", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig_stress_heatmap.png"), dpi=150)
    plt.close(fig)


if __name__ == "__main__":
    main()
