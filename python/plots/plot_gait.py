#!/usr/bin/python3
"""Figures of a RABBIT gait file (rcbf-gait-1, docs/gait.md): joint angles against the phase s, and a stick
figure of one step. Usage: /usr/bin/python3 plot_gait.py GAIT.yaml OUT_PREFIX [--torso 0.63]
Writes OUT_PREFIX_joints.png and OUT_PREFIX_stick.png. Independent of the C++ code: it re-evaluates the Bezier
polynomials and the kinematics (q1 = theta - q31 - beta(q41), rabbit.hpp conventions)."""
import argparse
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402

OUTPUTS = ["q31", "q32", "q41", "q42"]


def bezier(alpha, s):
    m = len(alpha) - 1
    return sum(a * math.comb(m, k) * s**k * (1 - s) ** (m - k) for k, a in enumerate(alpha))


def configuration(g, s):
    """q = [q31, q32, q41, q42, q1] on the zero dynamics surface at phase s."""
    lf, lt = g["model"]["femur_length"], g["model"]["tibia_length"]
    th = g["phase"]["theta_plus"] + s * (g["phase"]["theta_minus"] - g["phase"]["theta_plus"])
    qa = [bezier(g["bezier"]["coefficients"][n], s) for n in OUTPUTS]
    beta = math.atan2(lt * math.sin(qa[2]), lf + lt * math.cos(qa[2]))
    return qa + [th - qa[0] - beta]


def points(g, q, torso):
    """Stance foot at the origin; a link pointing down at absolute angle a ends at start - l (sin a, cos a)."""
    lf, lt = g["model"]["femur_length"], g["model"]["tibia_length"]
    q31, q32, q41, q42, q1 = q
    down = lambda a, l: np.array([-l * math.sin(a), -l * math.cos(a)])  # noqa: E731
    foot1 = np.zeros(2)
    knee1 = foot1 - down(q1 + q31 + q41, lt)
    hip = knee1 - down(q1 + q31, lf)
    knee2 = hip + down(q1 + q32, lf)
    foot2 = knee2 + down(q1 + q32 + q42, lt)
    top = hip + np.array([torso * math.sin(q1), torso * math.cos(q1)])
    return foot1, knee1, hip, knee2, foot2, top


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("gait")
    ap.add_argument("out_prefix")
    ap.add_argument("--torso", type=float, default=0.63, help="torso length for the stick figure (m)")
    a = ap.parse_args()
    with open(a.gait) as f:
        g = yaml.safe_load(f)
    s = np.linspace(0.0, 1.0, 201)
    qs = np.array([configuration(g, v) for v in s])
    p = g["properties"]

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, name in enumerate(OUTPUTS + ["q1"]):
        ax.plot(s, qs[:, i], label=name)
    ax.set_xlabel("phase s")
    ax.set_ylabel("angle (rad)")
    ax.set_title("step %.3f m, %.2f m/s, max|u| %.1f N m" % (p["step_length"], p["speed"], p["max_abs_torque"]))
    ax.grid(True, alpha=0.3)
    ax.legend(ncol=5, fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out_prefix + "_joints.png", dpi=120)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k, v in enumerate(np.linspace(0.0, 1.0, 9)):
        pts = points(g, configuration(g, v), a.torso)
        c = plt.cm.viridis(k / 8.0)
        f1, k1, hp, k2, f2, top = pts
        ax.plot([f1[0], k1[0], hp[0]], [f1[1], k1[1], hp[1]], "-", color=c, lw=2)
        ax.plot([hp[0], k2[0], f2[0]], [hp[1], k2[1], f2[1]], "--", color=c, lw=1.5)
        ax.plot([hp[0], top[0]], [hp[1], top[1]], "-", color=c, lw=3)
    sw = np.array([points(g, configuration(g, v), a.torso)[4] for v in s])
    ax.plot(sw[:, 0], sw[:, 1], "k:", lw=1, label="swing foot")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, stance foot at 0)")
    ax.set_ylabel("z (m)")
    ax.set_title("one step, s = 0 .. 1 (solid: stance leg, dashed: swing leg)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out_prefix + "_stick.png", dpi=120)


if __name__ == "__main__":
    main()
