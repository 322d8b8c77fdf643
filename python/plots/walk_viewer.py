#!/usr/bin/python3
"""viewer.html of one `rcbf walk` run: one self-contained page (data, script and style inline; no network) that
draws RABBIT on its stones with play / pause, a time scrubber, playback speed, the current step's barrier circles
and the plots h1-h3, N/(m g), F/N, the four torques, V and the QP fallbacks at the scrubber's sample
(docs/viewer.md).

Usage: /usr/bin/python3 walk_viewer.py DIR   (DIR holds trajectory.csv and summary.json; writes DIR/viewer.html)
Standard library only.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from walk_data import POINTS, load_position, read_walk  # noqa: E402

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "viewer")

# Every sample goes into the page; the digits kept per column (the CSV's own are 17 significant). Positions to
# 1e-5 m, times to 1e-6 s.
DECIMALS = {"t": 6, "h1": 5, "h2": 5, "h3": 5, "N_over_mg": 5, "F_over_N": 5, "u31": 3, "u32": 3, "u41": 3,
            "u42": 3}
SIGNIFICANT = {"V": 5}
INTEGER = ("step", "fallback")
POSITION_DECIMALS = 5


def number(v, decimals=None, significant=None):
    if not math.isfinite(v):
        return "null"
    if significant is not None:
        s = format(v, f".{significant}g")
    else:
        s = format(v, f".{decimals}f").rstrip("0").rstrip(".")
        if s in ("-0", ""):
            s = "0"
    return s


def column(values, key):
    if key in INTEGER:
        return "[" + ",".join(str(int(v)) for v in values) + "]"
    if key in SIGNIFICANT:
        return "[" + ",".join(number(v, significant=SIGNIFICANT[key]) for v in values) + "]"
    d = DECIMALS.get(key, POSITION_DECIMALS)
    return "[" + ",".join(number(v, decimals=d) for v in values) + "]"


def page_data(tr, summary):
    cfg = summary["config"]
    meta = {
        "controller": summary["controller"],
        "plant": summary.get("plant", "rigid"),
        "seed": summary["seed"],
        "load_kg": summary["load_kg"],
        "load_position": load_position(summary),
        "success": summary["success"],
        "failure": summary["failure"],
        "steps": summary["steps"],
        "sim_time": summary["sim_time"],
        "version": summary["version"],
        "barriers_in_qp": summary.get("barrier_circles_in_qp", True),
    }
    limits = {"normal_min": cfg["failure"]["normal_min"], "friction": cfg["failure"]["friction"],
              "torque": cfg["controller"]["torque_limit"]}
    keys = ["t", "step"] + [f"{p}_{a}" for p in POINTS for a in "xz"] + \
        ["h1", "h2", "h3", "N_over_mg", "F_over_N", "u31", "u32", "u41", "u42", "V", "fallback"]
    cols = "{" + ",".join(f'"{k}":{column(tr[k], k)}' for k in keys) + "}"
    head = {
        "meta": meta,
        "limits": limits,
        "stones": [[s["center"], s["width"], s.get("top", 0.0)] for s in summary["stones"]],
        "landings": [{"step": l["step"], "t": l["t"], "foot_x": l["foot_x"], "inside": l["inside"]}
                     for l in summary["landings"]],
        "barriers": summary.get("barrier_circles", []),
    }
    body = json.dumps(head, separators=(",", ":"), allow_nan=False)
    return body[:-1] + ',"cols":' + cols + "}"


def read(name):
    with open(os.path.join(HERE, name)) as f:
        return f.read()


def write_page(d, tr=None, summary=None):
    """Writes d/viewer.html from the walk's files (or their contents already read: read_walk(d))."""
    if tr is None:
        tr, summary = read_walk(d)
    page = read("walk.html")
    for key, text in (("/*@PLOT_JS@*/", read("plot.js")), ("/*@WALK_JS@*/", read("walk.js")),
                      ("/*@DATA@*/", page_data(tr, summary))):
        page = page.replace(key, text.replace("</script", "<\\/script"))
    out = os.path.join(d, "viewer.html")
    with open(out, "w") as f:
        f.write(page)
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    write_page(sys.argv[1])


if __name__ == "__main__":
    main()
