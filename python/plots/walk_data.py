"""The files of one `rcbf walk` folder (trajectory.csv, summary.json) as the viewer and the video read them.

trajectory.csv carries the model's forward kinematics of every sample (world frame, m): stance_foot, stance_knee,
hip, swing_knee, swing_foot, torso_top, each as <name>_x, <name>_z (docs/experiment.md); nothing here computes
kinematics, so the pictures follow the model the walk ran on.
"""
import csv
import json
import os

POINTS = ("stance_foot", "stance_knee", "hip", "swing_knee", "swing_foot", "torso_top")


def read_trajectory(path):
    """Columns of trajectory.csv as lists of floats (inf / nan kept as floats)."""
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = [[] for _ in header]
        for row in reader:
            for c, v in zip(cols, row):
                c.append(float(v))
    return dict(zip(header, cols))


def read_walk(d):
    """(trajectory columns, summary.json) of the walk folder d; raises SystemExit naming what is missing."""
    tr = read_trajectory(os.path.join(d, "trajectory.csv"))
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    if not tr or not tr.get("t"):
        raise SystemExit(f"{d}/trajectory.csv: no samples")
    missing = [f"{p}_{a}" for p in POINTS for a in "xz" if f"{p}_{a}" not in tr]
    if missing:
        raise SystemExit(f"{d}/trajectory.csv: columns {', '.join(missing)} missing (written by rcbf walk since "
                         "the viewer; rerun the walk)")
    return tr, summary


def load_position(summary):
    """The true load's position, m from the hip along the torso (summary.json model_options.load_position_m)."""
    return float(summary["model_options"]["load_position_m"])
