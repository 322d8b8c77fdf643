#!/usr/bin/python3
"""The viewer pages in a real browser (headless Chromium through Selenium; docs/viewer.md).

`rcbf walk` (a failing nominal walk and a successful robust one), `rcbf campaign` and `rcbf stress` write their
pages; Chromium loads each from file:// with no network; no console errors. The walk viewer: moving the scrubber to
time t draws the hip where trajectory.csv has it at t (read back from the page's canvas coordinates, and the pixel
there has the hip's colour); the trajectory's hip is the forward kinematics of its q with the model's lengths
(`rcbf model --json`), recomputed here; the barrier circles in the page give the g1-g3 the walk logged; the six
plots are drawn; the failure is marked; walk.mp4 has one frame per 1/25 s. The reports: every run in the table,
sorting by a column sorts it, the outcome maps hold every run, and the command of a run repeats it (a failing
nominal run and a successful robust one of the campaign, a run of a stress scenario with its own config).

Usage: RCBF_CLI=build/rcbf /usr/bin/python3 tests/apps/test_viewer.py
Exits 77 (CTest: skipped) when no browser can be used here, saying why.
"""
import csv
import json
import math
import os
import shlex
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

RCBF = os.path.abspath(os.environ.get("RCBF_CLI", "build/rcbf"))
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"
SKIP = 77


def browser_missing():
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "python3-selenium is not installed (scripts/install-deps.sh installs it)"
    for p in (CHROMIUM, CHROMEDRIVER):
        if not os.path.exists(p):
            return f"{p} not found (Debian packages chromium, chromium-driver: scripts/install-deps.sh)"
    return None


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def columns(rows):
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def run(cmd, cwd, ok=(0,)):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if p.returncode not in ok:
        raise AssertionError(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_listening(proc, port, what):
    deadline = time.time() + 60
    while True:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=1).close()
            return
        except OSError:
            if time.time() > deadline or proc.poll() is not None:
                proc.kill()
                raise RuntimeError(f"{what} did not listen on 127.0.0.1:{port}")
            time.sleep(0.1)


class Browser:
    """Headless Chromium driven by chromedriver. Both are started here and reached at 127.0.0.1 (chromedriver
    attaches to the running browser through debuggerAddress): selenium's Service and chromedriver's own launch
    connect to "localhost", which a machine without /etc/hosts (a bare debootstrap root: the fresh-machine check)
    cannot resolve."""

    def __init__(self):
        from selenium import webdriver
        self.profile = tempfile.mkdtemp(prefix="rcbf_chromium_")
        debug_port, driver_port = free_port(), free_port()
        self.chromium = subprocess.Popen(
            [CHROMIUM, "--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
             "--window-size=1200,1000", "--no-first-run", f"--user-data-dir={self.profile}",
             f"--remote-debugging-port={debug_port}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        wait_listening(self.chromium, debug_port, "chromium")
        self.service = subprocess.Popen([CHROMEDRIVER, f"--port={driver_port}"], stdout=subprocess.DEVNULL,
                                        stderr=subprocess.DEVNULL)
        wait_listening(self.service, driver_port, "chromedriver")
        o = webdriver.ChromeOptions()
        o.debugger_address = f"127.0.0.1:{debug_port}"
        o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        self.driver = webdriver.Remote(command_executor=f"http://127.0.0.1:{driver_port}", options=o)

    def open(self, path):
        self.driver.get("file://" + os.path.abspath(path))
        self.driver.get_log("browser")  # nothing may have been logged before this, see errors()
        return self.driver

    def errors(self, log):
        return [e for e in log if e["level"] == "SEVERE"]

    def load(self, path):
        """Loads the page and returns its console messages of level SEVERE (errors)."""
        self.driver.get("file://" + os.path.abspath(path))
        return self.errors(self.driver.get_log("browser"))

    def js(self, script, *args):
        return self.driver.execute_script(script, *args)

    def quit(self):
        self.driver.quit()
        for p in (self.service, self.chromium):
            p.terminate()
            p.wait()
        shutil.rmtree(self.profile, ignore_errors=True)


class Fixture:
    dir = None
    browser = None


def setUpModule():
    Fixture.dir = tempfile.mkdtemp(prefix="rcbf_viewer_")
    d = Fixture.dir
    # A failing nominal walk and a successful robust one (the README's demo pair).
    run([RCBF, "walk", "--controller", "nominal", "--load", "15", "--seed", "3", "--out", "walk_nominal"], d, (1,))
    run([RCBF, "walk", "--controller", "robust", "--load", "15", "--seed", "3", "--out", "walk_robust"], d)
    # The same on MuJoCo's compliant contact (its stance foot slips; its impacts take time).
    run([RCBF, "walk", "--plant", "mujoco", "--controller", "robust", "--load", "15", "--seed", "3", "--out",
         "walk_mujoco"], d, (0, 1))
    run([RCBF, "campaign", "--runs", "8", "--seed", "1", "--jobs", "2", "--no-progress", "--out", "campaign"], d)
    run([RCBF, "stress", "--runs", "3", "--seed", "1", "--scenarios", "paper,anywhere", "--controllers",
         "nominal,robust", "--jobs", "2", "--no-progress", "--out", "stress"], d)
    # A scenario that draws the MuJoCo contact: its report adds the contact map.
    run([RCBF, "stress", "--runs", "6", "--seed", "1", "--scenario-dir", "config/contact", "--scenarios", "contact",
         "--controllers", "robust", "--jobs", "2", "--no-progress", "--out", "stress_contact"], d)
    Fixture.browser = Browser()


def tearDownModule():
    if Fixture.browser:
        Fixture.browser.quit()
    if Fixture.dir and not os.environ.get("RCBF_KEEP"):
        shutil.rmtree(Fixture.dir, ignore_errors=True)


def model_lengths():
    m = json.loads(run([RCBF, "model", "--json"], Fixture.dir).stdout)
    return m


WALKS = ("walk_nominal", "walk_robust", "walk_mujoco")


class WalkViewer(unittest.TestCase):
    def walk(self, name):
        d = os.path.join(Fixture.dir, name)
        tr = columns(read_csv(os.path.join(d, "trajectory.csv")))
        with open(os.path.join(d, "summary.json")) as f:
            summary = json.load(f)
        return d, tr, summary

    def test_files_and_size(self):
        for name in WALKS:
            d, tr, summary = self.walk(name)
            page = os.path.join(d, "viewer.html")
            self.assertTrue(os.path.exists(page), page)
            with open(page) as f:
                text = f.read()
            for ref in ("src=\"http", "href=\"http", "src='http", "@import", "fetch(", "XMLHttpRequest"):
                self.assertNotIn(ref, text, f"{page} must be self-contained")
        d, tr, summary = self.walk("walk_robust")
        self.assertTrue(summary["success"])
        self.assertEqual(summary["steps"], 10)
        size = os.path.getsize(os.path.join(d, "viewer.html"))
        self.assertLess(size, 2_000_000, "viewer.html of a 10-step walk must stay under 2 MB")

    def test_video_frames(self):
        for name in WALKS:
            d, tr, summary = self.walk(name)
            mp4 = os.path.join(d, "walk.mp4")
            self.assertTrue(os.path.exists(mp4), mp4)
            p = run(["/usr/bin/ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                     "stream=nb_read_frames,width,height,codec_name", "-of", "json", mp4], d)
            s = json.loads(p.stdout)["streams"][0]
            self.assertEqual(s["codec_name"], "h264")
            self.assertEqual(int(s["nb_read_frames"]), int((tr["t"][-1] - tr["t"][0]) * 25) + 1)

    def test_kinematics_columns_are_the_model(self):
        # Independent forward kinematics (docs/rabbit.md section 2's absolute angles) with the model file's lengths.
        lengths = {link["name"]: link["length_m"] for link in model_lengths()["links"]}
        femur, tibia, torso = lengths["femur"], lengths["tibia"], lengths["torso"]
        for name in WALKS:
            d, tr, _ = self.walk(name)
            worst = 0.0
            for i in range(0, len(tr["t"]), 7):
                q31, q32, q41, q42, q1 = (tr[k][i] for k in ("q31", "q32", "q41", "q42", "q1"))
                a_f, a_t = q1 + q31, q1 + q31 + q41
                foot = (tr["stance_x"][i] + tr["slip"][i], 0.0)
                knee = (foot[0] + tibia * math.sin(a_t), foot[1] + tibia * math.cos(a_t))
                hip = (knee[0] + femur * math.sin(a_f), knee[1] + femur * math.cos(a_f))
                top = (hip[0] + torso * math.sin(q1), hip[1] + torso * math.cos(q1))
                b_f, b_t = q1 + q32, q1 + q32 + q42
                sknee = (hip[0] - femur * math.sin(b_f), hip[1] - femur * math.cos(b_f))
                sfoot = (sknee[0] - tibia * math.sin(b_t), sknee[1] - tibia * math.cos(b_t))
                for p, (x, z) in (("stance_knee", knee), ("hip", hip), ("torso_top", top), ("swing_knee", sknee),
                                  ("swing_foot", sfoot)):
                    worst = max(worst, abs(tr[p + "_x"][i] - x), abs(tr[p + "_z"][i] - z))
                # The logged swing foot relative to the stance foot agrees too.
                worst = max(worst, abs(sfoot[0] - foot[0] - tr["swing_x"][i]), abs(sfoot[1] - tr["swing_z"][i]))
            self.assertLess(worst, 1e-9, name)

    def test_barrier_circles_give_the_logged_barriers(self):
        for name in WALKS:
            d, tr, summary = self.walk(name)
            entries = summary["barrier_circles"]
            self.assertGreaterEqual(len(entries), summary["steps"])
            k, worst = 0, 0.0
            for i, t in enumerate(tr["t"]):
                while k + 1 < len(entries) and entries[k + 1]["t"] <= t:
                    k += 1
                e = entries[k]
                self.assertEqual(e["stance_x"], tr["stance_x"][i])
                r = (tr["swing_x"][i], tr["swing_z"][i])
                for o, g in zip(e["circles"], ("g1", "g2", "g3")):
                    dist = math.hypot(r[0] - o["cx"], r[1] - o["cz"])
                    value = o["r"] - dist if o["keep"] == "inside" else dist - o["r"]
                    if g == "g3" and e["exit_line"] is not None:  # g3 = max(O3, l_f - x_c2), barriers.exit_line
                        value = max(value, r[0] - e["exit_line"])
                    worst = max(worst, abs(value - tr[g][i]))
            self.assertLess(worst, 1e-9, name)

    def check_page(self, name):
        d, tr, summary = self.walk(name)
        b = Fixture.browser
        errors = b.load(os.path.join(d, "viewer.html"))
        self.assertEqual(errors, [], f"{name}: console errors")
        self.assertEqual(b.js("return window.rcbfViewer.samples"), len(tr["t"]))
        plots = b.js("return window.rcbfViewer.plots()")
        self.assertEqual([p["id"] for p in plots], ["h", "normal", "friction", "torque", "V", "fallback"])
        self.assertTrue(all(p["drawn"] for p in plots))
        self.assertEqual(plots[3]["series"], ["u31", "u32", "u41", "u42"])
        n = len(tr["t"])
        for frac in (0.0, 0.137, 0.5, 0.731, 0.998):
            i = int(frac * (n - 1))
            while tr["t"][i + 1] - tr["t"][i] < 1e-4:  # (a sample just before an impact: the next one)
                i += 1
            t = tr["t"][i] + 0.4 * (tr["t"][i + 1] - tr["t"][i])  # between samples i and i + 1
            b.js("const s = document.getElementById('scrubber'); s.value = arguments[0];"
                 "s.dispatchEvent(new Event('input'));", t)
            self.assertEqual(b.js("return window.rcbfViewer.index()"), i, f"{name} t = {t}")
            hip = b.js("return window.rcbfViewer.drawnHip()")
            self.assertAlmostEqual(hip["world"][0], tr["hip_x"][i], delta=1e-4)
            self.assertAlmostEqual(hip["world"][1], tr["hip_z"][i], delta=1e-4)
            self.assertEqual(b.js("return window.rcbfViewer.hipPixel()"), [255, 0, 255, 255])
            self.assertEqual(b.js("return window.rcbfViewer.barrierCircles()"), 3)
            # The readout is the sample's (not a decimated one).
            text = b.js("return document.getElementById('readout').textContent")
            self.assertIn(f"sample {i} ", text)
            shown = text[text.index("hip (") + 5:text.index(") m")].split(", ")
            self.assertAlmostEqual(float(shown[0]), tr["hip_x"][i], delta=1e-4)
            self.assertAlmostEqual(float(shown[1]), tr["hip_z"][i], delta=1e-4)
        return d, tr, summary

    def test_failing_walk_page(self):
        d, tr, summary = self.check_page("walk_nominal")
        f = summary["failure"]
        self.assertIsNotNone(f)
        b = Fixture.browser
        self.assertIn("failure: " + f["reason"], b.js("return document.getElementById('outcome').textContent"))
        b.js("document.getElementById('to-failure').click()")
        i = max(k for k, t in enumerate(tr["t"]) if t <= f["time"])
        self.assertEqual(b.js("return window.rcbfViewer.index()"), i)

    def test_mujoco_walk_page(self):
        d, tr, summary = self.check_page("walk_mujoco")
        self.assertEqual(summary["plant"], "mujoco")
        self.assertGreater(max(abs(v) for v in tr["slip"]), 0.0)  # the drawn stance foot follows its slip

    def test_successful_walk_page_plays(self):
        self.check_page("walk_robust")
        b = Fixture.browser
        b.js("window.rcbfViewer.seek(0); document.getElementById('speed').value = '1';"
             "document.getElementById('speed').dispatchEvent(new Event('change'));"
             "document.getElementById('play').click();")
        time.sleep(0.6)
        self.assertTrue(b.js("return window.rcbfViewer.playing()"))
        t = b.js("return window.rcbfViewer.time()")
        self.assertGreater(t, 0.1)
        b.js("document.getElementById('play').click();")
        self.assertFalse(b.js("return window.rcbfViewer.playing()"))
        self.assertEqual(b.js("return document.getElementById('outcome').textContent"), "success: 10 steps")


def summary_json(d):
    with open(os.path.join(d, "summary.json")) as f:
        return json.load(f)


class Reports(unittest.TestCase):
    def repeat(self, command, cwd, record):
        """Runs a report's command (plus --no-plots: the same walk, no pictures) and checks its outcome."""
        parts = shlex.split(command)
        self.assertEqual(parts[:2], ["rcbf", "walk"])
        run([RCBF] + parts[1:] + ["--no-plots"], cwd, (0, 1))
        out = parts[parts.index("--out") + 1]
        s = summary_json(os.path.join(cwd, out))
        self.assertEqual(s["success"], record["success"] == "1", command)
        self.assertEqual(s["steps"], int(record["steps"]), command)
        if record["success"] == "0":
            self.assertEqual(s["failure"]["reason"], record["reason"], command)
            self.assertAlmostEqual(s["failure"]["time"], float(record["fail_time"]), delta=1e-9)
        self.assertEqual(str(s["seed"]), record["seed"])
        self.assertEqual(s["model_options"]["link_hash"], record["link_hash"])

    def check_table(self, page, runs):
        b = Fixture.browser
        self.assertEqual(b.load(page), [], f"{page}: console errors")
        self.assertEqual(b.js("return window.rcbfReport.total"), len(runs))
        self.assertEqual(b.js("return window.rcbfReport.shown()"), len(runs))
        # Sort by clicking a header: ascending, then descending.
        header = b.driver.find_element("css selector", "#runs th[data-col='load']")
        header.click()
        loads = b.js("return window.rcbfReport.column('load')")
        self.assertEqual(loads, sorted(float(r["load"]) for r in runs))
        header.click()
        self.assertEqual(b.js("return window.rcbfReport.column('load')"), sorted(loads, reverse=True))
        cells = b.js("return Array.from(document.querySelectorAll('#runs tbody tr:first-child td'))"
                     ".map(td => td.textContent)")
        self.assertTrue(any(c.startswith("rcbf walk ") for c in cells))
        return b

    def test_campaign_report(self):
        d = os.path.join(Fixture.dir, "campaign")
        runs = read_csv(os.path.join(d, "runs.csv"))
        s = summary_json(d)
        b = self.check_table(os.path.join(d, "report.html"), runs)
        maps = b.js("return window.rcbfReport.maps()")
        self.assertEqual(sorted(m["controller"] for m in maps), ["nominal", "robust"])
        for m in maps:
            rs = [r for r in runs if r["controller"] == m["controller"]]
            self.assertEqual(m["successes"], sum(r["success"] == "1" for r in rs))
            self.assertEqual(m["failures"], sum(r["success"] == "0" for r in rs))
        rates = b.js("return Array.from(document.querySelectorAll('table.rates tr[data-controller]'))"
                     ".map(tr => Array.from(tr.children).map(td => td.textContent))")
        for row in rates:
            c = s["controllers"][row[0]]
            self.assertEqual(row[2], str(c["successes"]))
            lo, hi = c["wilson95"]
            self.assertEqual(row[4], f"{100 * lo:.1f} % - {100 * hi:.1f} %")
            for reason, n in c["failures"].items():
                self.assertIn(f"{reason} {n}", row[5])
        failing = [r for r in runs if r["controller"] == "nominal" and r["success"] == "0"]
        passing = [r for r in runs if r["controller"] == "robust" and r["success"] == "1"]
        self.assertTrue(failing and passing, "seed 1's first 8 runs have both (nominal 9 %, robust 100 % of 100)")
        for r in (failing[0], passing[0]):
            cmd = b.js("return window.rcbfReport.command('', arguments[0], arguments[1])", int(r["run"]),
                       r["controller"])
            self.assertIn(f"--campaign-seed {s['seed']} --run {r['run']}", cmd)
            self.repeat(cmd, Fixture.dir, r)

    def test_stress_report(self):
        d = os.path.join(Fixture.dir, "stress")
        with open(os.path.join(d, "stress.json")) as f:
            stress = json.load(f)
        runs = []
        for name in stress["order"]:
            for r in read_csv(os.path.join(d, name, "runs.csv")):
                r["scenario"] = name
                runs.append(r)
        b = self.check_table(os.path.join(d, "report.html"), runs)
        maps = b.js("return window.rcbfReport.maps()")
        self.assertEqual(len(maps), 4)
        self.assertEqual(sum(m["successes"] + m["failures"] for m in maps), len(runs))
        self.assertEqual(b.js("return window.rcbfReport.contactMaps()"), [])  # no drawn contact here
        r = next(r for r in runs if r["scenario"] == "anywhere" and r["controller"] == "robust")
        cmd = b.js("return window.rcbfReport.command('anywhere', arguments[0], 'robust')", int(r["run"]))
        self.assertIn("anywhere.yaml", cmd)
        self.repeat(cmd, Fixture.dir, r)

    def test_contact_report_has_the_contact_map(self):
        """A scenario drawing the contact: one contact map per controller, its 6 x 5 cells hold every run, and
        the successes per cell are those of runs.csv binned as python/plots/plot_contact.py bins them."""
        d = os.path.join(Fixture.dir, "stress_contact")
        runs = read_csv(os.path.join(d, "contact", "runs.csv"))
        for r in runs:
            r["scenario"] = "contact"
        b = self.check_table(os.path.join(d, "report.html"), runs)
        maps = b.js("return window.rcbfReport.contactMaps()")
        self.assertEqual([(m["group"], m["controller"]) for m in maps], [("contact", "robust")])
        cells = maps[0]["cells"]
        self.assertEqual(len(cells), 30)
        self.assertEqual(sum(n for _, n in cells), len(runs))
        self.assertEqual(sum(s for s, _ in cells), sum(r["success"] == "1" for r in runs))
        tc = [float(r["contact_timeconst"]) for r in runs]
        dr = [float(r["contact_dampratio"]) for r in runs]

        def cell(x, lo, hi, n):
            return min(n - 1, max(0, int((x - lo) / (hi - lo) * n)))
        expect = [[0, 0] for _ in range(30)]
        for r, t, z in zip(runs, tc, dr):
            k = cell(t, min(tc), max(tc), 6) * 5 + cell(z, min(dr), max(dr), 5)
            expect[k][0] += r["success"] == "1"
            expect[k][1] += 1
        self.assertEqual(cells, expect)


if __name__ == "__main__":
    why = browser_missing()
    if why:
        print(f"test_viewer: SKIPPED, no browser here: {why}")
        sys.exit(SKIP)
    if not os.path.exists(RCBF):
        sys.exit(f"test_viewer: {RCBF} not found (set RCBF_CLI)")
    unittest.main(verbosity=2)
