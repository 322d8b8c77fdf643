#!/usr/bin/python3
"""Figures of one `rcbf walk` run (paper Figs. 1-3): fig1_stick.png, fig2_cbf.png, fig3_contact.png.

Usage: /usr/bin/python3 plot_walk.py DIR   (DIR holds trajectory.csv, impacts.csv, summary.json)
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FEMUR, TIBIA, TORSO, TORSO_COM = 0.40, 0.40, 0.63, 0.24  # m (docs/rabbit.md section 1)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in (rows[0].keys() if rows else [])}


def leg(top, femur_angle, tibia_angle):
    """Knee and foot below `top` (hip); a positive absolute angle points the link backwards (Westervelt)."""
    knee = (top[0] - FEMUR * math.sin(femur_angle), top[1] - FEMUR * math.cos(femur_angle))
    foot = (knee[0] - TIBIA * math.sin(tibia_angle), knee[1] - TIBIA * math.cos(tibia_angle))
    return knee, foot


def points(tr, i):
    q31, q32, q41, q42, q1 = (tr[k][i] for k in ("q31", "q32", "q41", "q42", "q1"))
    knee1, foot1 = leg((0.0, 0.0), q1 + q31, q1 + q31 + q41)
    # Hip relative to the stance foot, then everything in the world frame.
    hip = (tr["stance_x"][i] - foot1[0], -foot1[1])
    knee1, foot1 = leg(hip, q1 + q31, q1 + q31 + q41)
    knee2, foot2 = leg(hip, q1 + q32, q1 + q32 + q42)
    top = (hip[0] + TORSO * math.sin(q1), hip[1] + TORSO * math.cos(q1))
    return hip, knee1, foot1, knee2, foot2, top, q1


def fig_stick(tr, summary, out):
    fig, ax = plt.subplots(figsize=(12, 3.6))
    for s in summary["stones"]:
        ax.add_patch(plt.Rectangle((s["center"] - s["width"] / 2, -0.04), s["width"], 0.04, color="0.35"))
    n = len(tr["t"])
    load = summary.get("load_kg", 0.0)
    pos = summary["model_options"]["load_position"]
    pos = TORSO_COM if isinstance(pos, str) else float(pos)
    worst = 0.0
    for i in range(0, n, max(1, n // 60)):
        hip, k1, f1, k2, f2, top, q1 = points(tr, i)
        rel = (f2[0] - f1[0], f2[1] - f1[1])
        worst = max(worst, abs(rel[0] - tr["swing_x"][i]), abs(rel[1] - tr["swing_z"][i]))
        ax.plot([f1[0], k1[0], hip[0]], [f1[1], k1[1], hip[1]], color="tab:blue", lw=0.8)
        ax.plot([f2[0], k2[0], hip[0]], [f2[1], k2[1], hip[1]], color="tab:red", lw=0.8)
        ax.plot([hip[0], top[0]], [hip[1], top[1]], color="k", lw=0.8)
        if load > 0:
            ax.plot(hip[0] + pos * math.sin(q1), hip[1] + pos * math.cos(q1), "o", color="tab:orange",
                    ms=2 + 0.4 * load, alpha=0.6)
    for l in summary["landings"]:
        ax.plot(l["foot_x"], 0.0, "v", color="tab:green" if l["inside"] else "tab:red", ms=6)
    if worst > 1e-6:
        print(f"plot_walk.py: warning: stick figure kinematics differ from the logged swing foot by {worst:.2e} m")
    ok = "success" if summary["success"] else "failure: " + summary["failure"]["reason"]
    plant = summary.get("plant", "rigid")
    ax.set_title(f"{summary['controller']} controller, {load:g} kg load, seed {summary['seed']}, {plant} plant: {ok}")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def fig_cbf(tr, summary, out):
    fig, axs = plt.subplots(3, 1, figsize=(8, 6.5), sharex=True)
    for ax, key in zip(axs, ("h1", "h2", "h3")):
        ax.plot(tr["t"], tr[key], lw=1)
        ax.axhline(0.0, color="r", lw=0.8, ls="--")
        ax.set_ylabel(f"{key} (m/s)")
        lo = min(tr[key]) if tr[key] else 0
        ax.set_ylim(min(lo, 0) - 0.1 * abs(lo) - 0.05, max(tr[key]) * 1.05 + 0.05)
    axs[0].set_title(f"footstep barriers h = gamma_b g + g' (eq. 20), {summary['controller']}, "
                     f"{summary['load_kg']:g} kg")
    axs[2].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def fig_contact(tr, summary, out):
    cfg = summary["config"]["failure"]
    fig, axs = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    axs[0].plot(tr["t"], tr["N_over_mg"], lw=1)
    axs[0].axhline(cfg["normal_min"], color="r", lw=0.8, ls="--", label=f"{cfg['normal_min']} m g")
    axs[0].set_ylabel("N / (m g)")
    axs[0].legend(loc="upper right")
    axs[1].plot(tr["t"], tr["F_over_N"], lw=1)
    for s in (-1, 1):
        axs[1].axhline(s * cfg["friction"], color="r", lw=0.8, ls="--")
    axs[1].set_ylabel("F / N")
    axs[1].set_xlabel("t (s)")
    axs[0].set_title(f"stance-foot contact force, {summary.get('plant', 'rigid')} plant (m = 32 kg), {summary['controller']}, "
                     f"{summary['load_kg']:g} kg")
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    tr = read_csv(os.path.join(d, "trajectory.csv"))
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    if not tr:
        sys.exit("plot_walk.py: empty trajectory.csv")
    fig_stick(tr, summary, os.path.join(d, "fig1_stick.png"))
    fig_cbf(tr, summary, os.path.join(d, "fig2_cbf.png"))
    fig_contact(tr, summary, os.path.join(d, "fig3_contact.png"))


if __name__ == "__main__":
    main()
