#!/usr/bin/python3
"""report.html of an `rcbf campaign` or `rcbf stress` folder: one self-contained page (data, script and style
inline; no network) with the success rates and their 95 % Wilson intervals, the failure reasons, an outcome map
per controller (and, where the runs draw the MuJoCo contact, a contact map: success over time constant x damping
ratio, drawn by report.js from runs.csv's contact columns) and a sortable table of every run with the `rcbf walk` command that repeats it (docs/viewer.md).

Usage:
  /usr/bin/python3 report.py campaign DIR [--config FILE] [--plant KIND]
      DIR holds runs.csv, summary.json (a finished campaign or shard); --config, --plant: the campaign's own
      flags (they choose the draws' config and the plant), repeated in each command.
  /usr/bin/python3 report.py stress DIR
      DIR holds stress.json and DIR/<scenario>/runs.csv; each command names its scenario's config file.
Writes DIR/report.html. Standard library only. The commands are meant to be run from the folder the campaign ran
in (the page names it).
"""
import csv
import json
import math
import os
import shlex
import sys

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "viewer")
DATA_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# seed stays text: a 64-bit run seed does not fit a double (nor a JavaScript number).
NUMERIC = ("run", "load", "mean_step", "fail_time", "fail_step", "fail_value", "fail_margin", "steps",
           "min_landing_margin", "min_h1", "min_h2", "min_normal_ratio", "max_friction_ratio", "max_abs_u",
           "qp_fallbacks", "sim_time", "load_position", "link_error_max", "max_slip", "max_height_change",
           "contact_timeconst", "contact_dampratio", "contact_friction", "foot_radius")
INTEGER = ("run", "fail_step", "steps", "qp_fallbacks")
TABLE = ["scenario", "run", "controller", "success", "reason", "fail_time", "fail_step", "steps", "load",
         "load_position", "mean_step", "link_error_max", "min_landing_margin", "min_normal_ratio",
         "max_friction_ratio", "max_abs_u", "qp_fallbacks", "seed", "plant", "command"]


def read_runs(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = []
    for r in rows:
        d = dict(r)
        for k in NUMERIC:
            if k in d:
                v = d[k]
                if k in INTEGER:
                    d[k] = int(v) if v not in ("", "nan") else None
                else:
                    x = float(v) if v != "" else math.nan
                    d[k] = x if math.isfinite(x) else None
        d["success"] = d["success"] == "1"
        out.append(d)
    out.sort(key=lambda r: (r["run"], r["controller"]))
    return out


def walk_command(campaign_seed, r, extra):
    """The `rcbf walk` command that repeats run r (its draw: campaign seed and run index; its controller)."""
    out = f"walk_run{r['run']}_{r['controller']}"
    parts = ["rcbf", "walk", "--controller", r["controller"], "--campaign-seed", str(campaign_seed), "--run",
             str(r["run"])] + extra + ["--out", out]
    return " ".join(shlex.quote(p) for p in parts)


def controller_stats(block):
    return [{"name": name, "runs": c["runs"], "successes": c["successes"], "success_rate": c["success_rate"],
             "wilson95": c.get("wilson95", [c["success_rate"], c["success_rate"]]), "failures": c["failures"]}
            for name, c in block.items()]


def resolved(path):
    """A data file the suite found (relative to the current folder, else the data folder), as the walk needs it."""
    if os.path.exists(path) or os.path.isabs(path):
        return path
    alt = os.path.join(DATA_ROOT, path)
    return alt if os.path.exists(alt) else path


def table_rows(groups_runs, columns):
    return [[r.get(c) if c in r else None for c in columns] for r in groups_runs]


def campaign_data(d, extra):
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    runs = read_runs(os.path.join(d, "runs.csv"))
    for r in runs:
        r["scenario"] = ""
        r["command"] = walk_command(summary["seed"], r, extra)
    shard = summary.get("shard")
    title = f"rcbf campaign: {summary['runs']} runs, seed {summary['seed']}" + \
        (f", shard {shard['index']}/{shard['count']} ({len({r['run'] for r in runs})} runs here)" if shard else "")
    plant = summary.get("config", {}).get("plant", {}).get("kind", "rigid")
    meta = (f"{plant} plant; {summary['version']}; QP kernel {summary.get('qp_kernel', '?')}; "
            f"folder {os.path.abspath(d)}; commands from {os.getcwd()}")
    groups = [{"name": "", "set": "", "file": "", "controllers": controller_stats(summary["controllers"])}]
    return "campaign", title, meta, groups, runs


def stress_data(d):
    with open(os.path.join(d, "stress.json")) as f:
        stress = json.load(f)
    runs, groups = [], []
    for name in stress["order"]:
        sc = stress["scenarios"][name]
        file = resolved(sc["file"])
        rs = read_runs(os.path.join(d, name, "runs.csv"))
        for r in rs:
            r["scenario"] = name
            r["command"] = walk_command(stress["seed"], r, ["--config", file])
        runs += rs
        groups.append({"name": name, "set": sc["set"] + "; bounds " + sc["bounds"], "file": sc["file"],
                       "controllers": controller_stats(sc["controllers"])})
    shard = stress.get("shard")
    title = f"rcbf stress: {len(groups)} scenarios x {stress['runs']} runs, seed {stress['seed']}" + \
        (f", shard {shard['index']}/{shard['count']}" if shard else "")
    meta = (f"{stress['version']}; QP kernel {stress.get('qp_kernel', '?')}; folder {os.path.abspath(d)}; "
            f"commands from {os.getcwd()}")
    return "stress", title, meta, groups, runs


def read(name):
    with open(os.path.join(HERE, name)) as f:
        return f.read()


def write_report(d, kind, extra=()):
    """Writes d/report.html; extra: the campaign's --config / --plant flags (campaign only)."""
    kind, title, meta, groups, runs = campaign_data(d, list(extra)) if kind == "campaign" else stress_data(d)
    columns = list(dict.fromkeys(TABLE + [k for r in runs[:1] for k in r]))
    table = [c for c in TABLE if c != "scenario" or kind == "stress"]
    data = {"kind": kind, "title": title, "meta": meta, "groups": groups, "columns": columns,
            "table_columns": table, "rows": table_rows(runs, columns)}
    page = read("report.html")
    for key, text in (("/*@PLOT_JS@*/", read("plot.js")), ("/*@REPORT_JS@*/", read("report.js")),
                      ("/*@DATA@*/", json.dumps(data, separators=(",", ":"), allow_nan=False))):
        page = page.replace(key, text.replace("</", "<\\/") if key == "/*@DATA@*/" else text)
    out = os.path.join(d, "report.html")
    with open(out, "w") as f:
        f.write(page)
    return out


def main():
    args = sys.argv[1:]
    if len(args) < 2 or args[0] not in ("campaign", "stress"):
        sys.exit(__doc__)
    kind, d, rest = args[0], args[1], args[2:]
    extra = []
    while rest:
        if kind == "campaign" and rest[0] in ("--config", "--plant") and len(rest) >= 2:
            extra += rest[:2]
            rest = rest[2:]
        else:
            sys.exit(__doc__)
    write_report(d, kind, extra)


if __name__ == "__main__":
    main()
