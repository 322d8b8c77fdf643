#!/usr/bin/python3
"""walk.mp4 of one `rcbf walk` run: RABBIT on its stones with the current step's barrier circles, the whole
terrain in view, in real time (FPS frames a second of simulated time, each showing the last control sample at or
before its time). Drawn with matplotlib (Agg; the stones and titles once, the robot, circles and clock on top of
them each frame) and encoded by Debian's ffmpeg (H.264). The failure, if any, is marked from its time on.
(docs/viewer.md; the viewer, viewer.html, follows the robot at a larger scale.)

Usage: /usr/bin/python3 walk_video.py DIR   (DIR holds trajectory.csv, summary.json; writes DIR/walk.mp4)
"""
import bisect
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from walk_data import load_position, read_walk  # noqa: E402

FPS = 25          # frames per simulated second (real time)
WIDTH = 960       # px; the height follows from the terrain's extent (equal axes)
MARGIN = 0.6      # m of view before the first stone and after the last
Z_VIEW = (-0.12, 1.62)  # m
FFMPEG = "/usr/bin/ffmpeg"


def even(x):
    return int(round(x / 2.0)) * 2


def write_video(d, tr, summary):
    """Writes d/walk.mp4 from the walk's files as read_walk(d) returns them; False when there is no ffmpeg."""
    ffmpeg = FFMPEG if os.path.exists(FFMPEG) else shutil.which("ffmpeg")
    if not ffmpeg:
        print("walk_video.py: ffmpeg not found: walk.mp4 skipped", file=sys.stderr)
        return False
    t = tr["t"]
    failure = summary["failure"]
    barriers = summary.get("barrier_circles", [])  # in time order, each from its t on
    starts = [b["t"] for b in barriers]
    load = summary["load_kg"]
    pos = load_position(summary)
    stones = summary["stones"]
    x0 = min(stones[0]["center"], min(tr["hip_x"])) - MARGIN
    x1 = max(stones[-1]["center"], max(tr["hip_x"])) + MARGIN
    height = even(WIDTH * (Z_VIEW[1] - Z_VIEW[0]) / (x1 - x0) / 0.9)  # the axes take 90 % of the height
    x1 = x0 + WIDTH * (Z_VIEW[1] - Z_VIEW[0]) / (0.9 * height)  # equal axes, exactly

    dpi = 100
    fig = plt.figure(figsize=(WIDTH / dpi, height / dpi), dpi=dpi)
    ax = fig.add_axes([0.0, 0.0, 1.0, 0.9])
    ax.set_axis_off()
    ax.set_xlim(x0, x1)
    ax.set_ylim(*Z_VIEW)
    base = min(s.get("top", 0.0) for s in stones) - 0.05  # blocks from each top down to below the lowest
    for s in stones:
        top = s.get("top", 0.0)
        ax.add_patch(Rectangle((s["center"] - s["width"] / 2, base), s["width"], top - base, color="0.4"))
    ok = "success" if summary["success"] else "failure: " + failure["reason"]
    fig.text(0.01, 0.97, f"{summary['controller']} controller, {summary.get('plant', 'rigid')} plant, {load:g} kg, "
             f"seed {summary['seed']}: {ok}", va="top", fontsize=9)
    circles = [Circle((0, 0), 0.1, fill=False, ls="--", lw=1.0, animated=True) for _ in range(3)]
    for c in circles:
        ax.add_patch(c)
    stance, = ax.plot([], [], color="tab:blue", lw=2.5, solid_capstyle="round", animated=True)
    swing, = ax.plot([], [], color="tab:red", lw=2.5, solid_capstyle="round", animated=True)
    torso, = ax.plot([], [], color="0.2", lw=3.5, solid_capstyle="round", animated=True)
    load_dot, = ax.plot([], [], "o", color="tab:orange", ms=2 + 0.3 * load, animated=True)
    hip_dot, = ax.plot([], [], "o", color="magenta", ms=4, animated=True)
    landed, = ax.plot([], [], "v", color="tab:green", ms=5, animated=True)
    missed, = ax.plot([], [], "v", color="tab:red", ms=7, animated=True)
    failed, = ax.plot([], [], "x", color="tab:red", ms=12, mew=2.5, animated=True)
    clock = fig.text(0.99, 0.97, "", va="top", ha="right", fontsize=9, family="monospace", animated=True)
    animated = circles + [landed, missed, stance, swing, torso, load_dot, hip_dot, failed, clock]
    fig.canvas.draw()
    background = fig.canvas.copy_from_bbox(fig.bbox)
    if failure:
        k = max(0, bisect.bisect_right(t, failure["time"]) - 1)
        fail_at = ([tr["hip_x"][k]], [tr["hip_z"][k]])

    out = os.path.join(d, "walk.mp4")
    w, h = fig.canvas.get_width_height()
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba", "-s", f"{w}x{h}",
           "-r", str(FPS), "-i", "-", "-c:v", "libx264", "-preset", "ultrafast", "-crf", "28", "-pix_fmt", "yuv420p",
           "-movflags", "+faststart", out]
    proc = subprocess.Popen(cmd, stdin=subprocess.PIPE)
    frames = int((t[-1] - t[0]) * FPS) + 1
    shown = None
    try:
        for f in range(frames):
            now = t[0] + f / FPS
            i = max(0, bisect.bisect_right(t, now) - 1)

            def xz(*names):
                return [tr[n + "_x"][i] for n in names], [tr[n + "_z"][i] for n in names]

            stance.set_data(*xz("stance_foot", "stance_knee", "hip"))
            swing.set_data(*xz("swing_foot", "swing_knee", "hip"))
            torso.set_data(*xz("hip", "torso_top"))
            hx, hz = tr["hip_x"][i], tr["hip_z"][i]
            hip_dot.set_data([hx], [hz])
            if load > 0:
                tx, tz = tr["torso_top_x"][i], tr["torso_top_z"][i]
                length = ((tx - hx) ** 2 + (tz - hz) ** 2) ** 0.5
                load_dot.set_data([hx + pos / length * (tx - hx)], [hz + pos / length * (tz - hz)])
            k = bisect.bisect_right(starts, t[i]) - 1
            if k != shown:
                shown = k
                b = barriers[k] if k >= 0 else None
                for c, o in zip(circles, b["circles"] if b else []):
                    c.set_center((b["stance_x"] + o["cx"], o["cz"]))
                    c.set_radius(o["r"])
                    c.set_edgecolor("tab:green" if o["keep"] == "inside" else "tab:red")
                for c in circles:
                    c.set_visible(b is not None)
                done = [l for l in summary["landings"] if l["t"] <= t[i]]
                landed.set_data([l["foot_x"] for l in done if l["inside"]], [0.0 for l in done if l["inside"]])
                missed.set_data([l["foot_x"] for l in done if not l["inside"]],
                                [0.0 for l in done if not l["inside"]])
            text = f"t = {t[i]:.2f} s  step {int(tr['step'][i])}"
            if failure and t[i] >= failure["time"]:
                failed.set_data(*fail_at)
                text = f"failure: {failure['reason']} at t = {failure['time']:.3f} s   " + text
            clock.set_text(text)
            clock.set_color("tab:red" if failure and t[i] >= failure["time"] else "black")
            fig.canvas.restore_region(background)
            for a in animated:
                (ax if a is not clock else fig).draw_artist(a)
            proc.stdin.write(fig.canvas.buffer_rgba())
    finally:
        proc.stdin.close()
        rc = proc.wait()
        plt.close(fig)
    if rc != 0:
        sys.exit(f"walk_video.py: ffmpeg failed (exit {rc})")
    return True


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    tr, summary = read_walk(sys.argv[1])
    write_video(sys.argv[1], tr, summary)


if __name__ == "__main__":
    main()
