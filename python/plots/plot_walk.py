#!/usr/bin/python3
"""Pictures of one `rcbf walk` run: viewer.html (walk_viewer.py, standard library only), then with matplotlib the
paper's Figs. 1-3 (fig1_stick.png, fig2_cbf.png, fig3_contact.png) and walk.mp4 (walk_video.py, through ffmpeg).
One process for all of them: the trajectory is read once and matplotlib imported once (docs/viewer.md).

Usage: /usr/bin/python3 plot_walk.py DIR   (DIR holds trajectory.csv, impacts.csv, summary.json)
"""
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    plt = None

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import walk_viewer  # noqa: E402
from walk_data import load_position, read_walk  # noqa: E402


def points(tr, i):
    """The model's key points at sample i (trajectory.csv, world frame) and the torso angle."""
    p = tuple((tr[n + "_x"][i], tr[n + "_z"][i])
              for n in ("hip", "stance_knee", "stance_foot", "swing_knee", "swing_foot", "torso_top"))
    return p + (tr["q1"][i],)


def fig_stick(tr, summary, out):
    fig, ax = plt.subplots(figsize=(12, 3.6))
    # The stones as blocks from their tops (summary.json `top`, 0 on flat terrain) down to 4 cm below the lowest.
    base = min(s.get("top", 0.0) for s in summary["stones"]) - 0.04
    for s in summary["stones"]:
        top = s.get("top", 0.0)
        ax.add_patch(plt.Rectangle((s["center"] - s["width"] / 2, base), s["width"], top - base, color="0.35"))
    n = len(tr["t"])
    load = summary.get("load_kg", 0.0)
    pos = load_position(summary)
    for i in range(0, n, max(1, n // 60)):
        hip, k1, f1, k2, f2, top, q1 = points(tr, i)
        length = math.hypot(top[0] - hip[0], top[1] - hip[1])
        ax.plot([f1[0], k1[0], hip[0]], [f1[1], k1[1], hip[1]], color="tab:blue", lw=0.8)
        ax.plot([f2[0], k2[0], hip[0]], [f2[1], k2[1], hip[1]], color="tab:red", lw=0.8)
        ax.plot([hip[0], top[0]], [hip[1], top[1]], color="k", lw=0.8)
        if load > 0:
            ax.plot(hip[0] + pos / length * (top[0] - hip[0]), hip[1] + pos / length * (top[1] - hip[1]), "o",
                    color="tab:orange", ms=2 + 0.4 * load, alpha=0.6)
    for l in summary["landings"]:
        ax.plot(l["foot_x"], 0.0, "v", color="tab:green" if l["inside"] else "tab:red", ms=6)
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
    tr, summary = read_walk(d)
    walk_viewer.write_page(d, tr, summary)
    if plt is None:
        sys.exit("plot_walk.py: matplotlib is missing for " + sys.executable + ": figures and walk.mp4 skipped "
                 "(viewer.html is written)")
    import walk_video
    fig_stick(tr, summary, os.path.join(d, "fig1_stick.png"))
    fig_cbf(tr, summary, os.path.join(d, "fig2_cbf.png"))
    fig_contact(tr, summary, os.path.join(d, "fig3_contact.png"))
    walk_video.write_video(d, tr, summary)


if __name__ == "__main__":
    main()
