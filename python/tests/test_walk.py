"""rcbf.walking experiment entry points from Python: seeded terrain and run draws against a pure-Python
mt19937_64 / SplitMix64, config and runs.csv round trips, and (when the gait file exists) one nominal walk
whose logged contact forces are recomputed on the loaded true plant."""
import json
import os
import tempfile
import unittest

import numpy as np

import rcbf.model as model
import rcbf.walking as walking

MASK = (1 << 64) - 1


class MT19937_64:
    """The standard 64-bit Mersenne Twister (std::mt19937_64), written from its definition."""

    def __init__(self, seed):
        self.mt = [seed & MASK]
        for i in range(1, 312):
            self.mt.append((6364136223846793005 * (self.mt[-1] ^ (self.mt[-1] >> 62)) + i) & MASK)
        self.i = 312

    def __call__(self):
        if self.i >= 312:
            for k in range(312):
                x = (self.mt[k] & 0xFFFFFFFF80000000) | (self.mt[(k + 1) % 312] & 0x7FFFFFFF)
                xa = x >> 1
                if x & 1:
                    xa ^= 0xB5026F5AA96619E9
                self.mt[k] = self.mt[(k + 156) % 312] ^ xa
            self.i = 0
        y = self.mt[self.i]
        self.i += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        y ^= y >> 43
        return y & MASK


def uniform01(rng):
    return (rng() >> 11) * 2.0 ** -53


def split_mix(seed, stream):
    z = (seed + 0x9E3779B97F4A7C15 * (stream + 1)) & MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return z ^ (z >> 31)


class ControllerNames(unittest.TestCase):
    """The one table of controller names (controller_kind.hpp) from Python."""

    def test_names_round_trip_and_map_to_the_qp_form(self):
        import rcbf.control as control
        K, M = walking.ControllerKind, control.Mode
        expect = {K.Nominal: ("nominal", M.Nominal, True), K.Robust: ("robust", M.Robust, True),
                  K.Clf: ("clf", M.Nominal, False), K.RobustClf: ("robust-clf", M.RobustClf, False),
                  K.Adaptive: ("adaptive", M.Robust, True)}
        for kind, (name, mode, barriers) in expect.items():
            self.assertEqual(str(kind), name)
            self.assertEqual(walking.controller_kind_from_string(name), kind)
            self.assertEqual(walking.control_mode(kind), mode)
            self.assertEqual(walking.uses_footstep_barriers(kind), barriers)
            self.assertEqual(walking.is_robust(kind), mode != M.Nominal)
        with self.assertRaisesRegex(ValueError, "^controller: expected nominal, robust, clf, robust-clf or adaptive, "
                                                "got 'fast'$"):
            walking.controller_kind_from_string("fast")


class Seeds(unittest.TestCase):
    def test_python_mersenne_twister_is_the_standard_one(self):
        rng = MT19937_64(5489)  # C++ [rand.predef]: the 10000th draw of a default mt19937_64
        for _ in range(9999):
            rng()
        self.assertEqual(rng(), 9981545732273789042)

    def test_derive_seed(self):
        for seed, stream in [(1, 0), (1, 1), (3, 99), (2 ** 63 + 5, 7)]:
            self.assertEqual(walking.derive_seed(seed, stream), split_mix(seed, stream))

    def test_terrain_matches_python_draw(self):
        s = walking.TerrainSettings()
        for seed in (1, 3, 12345):
            t = walking.make_terrain(s, seed)
            self.assertEqual(t.steps(), s.stones)
            rng, x = MT19937_64(seed), 0.0
            self.assertEqual(t.stones[0].center, 0.0)
            for k in range(1, s.stones + 1):
                x += s.step_min + (s.step_max - s.step_min) * uniform01(rng)
                self.assertAlmostEqual(t.stones[k].center, x, places=13)
                self.assertEqual(t.stones[k].width, s.width)
            self.assertAlmostEqual(t.mean_step_length(), x / s.stones, places=13)
        bad = walking.TerrainSettings()
        bad.step_min = 0.01
        with self.assertRaises(ValueError):
            walking.make_terrain(bad, 1)

    def test_run_draws(self):
        cfg = walking.ExperimentConfig()
        for index in range(5):
            d = walking.draw_run(7, index, cfg)
            seed = split_mix(7, index)
            self.assertEqual(d.seed, seed)
            load = cfg.load_min + (cfg.load_max - cfg.load_min) * uniform01(MT19937_64(split_mix(seed, 1)))
            self.assertAlmostEqual(d.load, load, places=13)


class Files(unittest.TestCase):
    def test_config_round_trip(self):
        cfg = walking.ExperimentConfig()
        cfg.controller.eps = 0.2
        cfg.load_max = 12.0
        cfg.terrain.stones = 4
        back = walking.parse_experiment_config(walking.config_to_yaml(cfg), "round-trip")
        self.assertEqual((back.controller.eps, back.load_max, back.terrain.stones), (0.2, 12.0, 4))
        self.assertEqual(walking.config_to_yaml(back), walking.config_to_yaml(cfg))
        with self.assertRaises(ValueError):
            walking.parse_experiment_config("no_such_key: 1\n", "bad.yaml")
        loosened = walking.ExperimentConfig()
        loosened.failure.friction = 0.9  # failure criteria may be tightened, never loosened
        with self.assertRaises(ValueError):
            loosened.validate()

    def test_walker_names_a_missing_gait_file(self):
        cfg = walking.ExperimentConfig()
        cfg.gaits.files = ["gaits/no_such_gait.yaml"]
        with self.assertRaises(ValueError) as ctx:
            walking.Walker(cfg)
        self.assertIn("no_such_gait.yaml", str(ctx.exception))

    def test_run_line_round_trip(self):
        header = walking.run_columns()
        self.assertEqual(header[:5], ["run", "seed", "load", "mean_step", "controller"])
        rest = {"plant": "mujoco", "max_slip": "0.0031"}
        line = ",".join(["3", "99", "12.5", "0.45", "robust", "1", "none"] + [rest.get(c, "0") for c in header[7:]])
        rec = walking.parse_run_line(line, "x.csv")
        self.assertEqual((rec.run, rec.seed, rec.load, rec.controller, rec.success),
                         (3, 99, 12.5, walking.ControllerKind.Robust, True))
        self.assertEqual((str(rec.plant), rec.max_slip), ("mujoco", 0.0031))
        again = walking.parse_run_line(walking.format_run_line(rec), "x.csv")
        self.assertEqual(walking.format_run_line(again), walking.format_run_line(rec))


def gait_files_present():
    # The nominal controller needs the gait file(s) only (the bounds file is read by the robust kinds).
    return all(os.path.exists(walking.resolve_path(p)) for p in walking.ExperimentConfig().gaits.files)


@unittest.skipUnless(gait_files_present(), "gait file not in the source tree yet")
class OneWalk(unittest.TestCase):
    def test_nominal_walk_logs_true_contact_forces(self):
        cfg = walking.ExperimentConfig()
        cfg.terrain.stones = 3
        walker = walking.Walker(cfg)
        load = 5.0
        res = walker.walk(walking.WalkOptions(walking.ControllerKind.Nominal, load=load, seed=3, record=True))
        self.assertEqual(res.options.load, load)
        tr = res.trajectory()
        n = tr["t"].size
        self.assertEqual(n, len(tr["x"]))
        self.assertGreater(n, 10)
        self.assertTrue(np.all(np.diff(tr["t"]) > 0))
        self.assertLessEqual(np.abs(tr["u"]).max(), cfg.controller.torque_limit + 1e-9)
        truth = walking.Rabbit.load(walking.resolve_path(cfg.model), model.Options(load_mass=load))
        ws = walking.RabbitWorkspace(truth)
        for i in range(0, n, max(1, n // 20)):
            lam = walking.ground_reaction_force(truth, ws, tr["x"][i], tr["u"][i])
            np.testing.assert_allclose(tr["lambda"][i], lam, rtol=1e-9, atol=1e-9)
            np.testing.assert_allclose(tr["swing"][i], walking.swing_foot(truth, ws, tr["x"][i]).p, atol=1e-12)
        # Each landing's step length is the distance between consecutive stance feet.
        stance = [0.0] + [l.foot_x for l in res.landings]
        for l, a, b in zip(res.landings, stance[:-1], stance[1:]):
            self.assertAlmostEqual(l.step_length, b - a, places=12)
        self.assertEqual(res.success, res.failure is None)
        # The run's extremes are those of the logged true-plant forces (m g of the nominal 32 kg robot).
        normal = tr["lambda"][:, 1] / (32.0 * 9.81)
        self.assertAlmostEqual(res.extremes.min_normal_ratio, normal.min(), places=12)
        if res.failure is not None and res.failure.reason == walking.FailureReason.NormalForce:
            self.assertAlmostEqual(res.failure.value, normal[-1], places=12)
            self.assertLess(res.failure.value, cfg.failure.normal_min)

    def test_campaign_repeats_single_walks(self):
        # Every campaign record equals the single walk on its draw (`rcbf walk --seed S --load L` repeats a run).
        cfg = walking.ExperimentConfig()
        cfg.terrain.stones = 2
        with tempfile.TemporaryDirectory() as out:
            s = walking.CampaignSettings()
            s.runs, s.seed, s.jobs, s.controllers, s.out_dir, s.progress = 2, 5, 2, [walking.ControllerKind.Nominal], out, False
            res = walking.run_campaign(s, cfg)
            self.assertTrue(res.complete)
            self.assertEqual(res.new_records, 2)
            on_disk = walking.read_runs(os.path.join(out, "runs.csv"))
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
        on_disk = sorted(on_disk, key=lambda r: (r.run, str(r.controller)))  # appended in completion order
        self.assertEqual([walking.format_run_line(r) for r in on_disk],
                         [walking.format_run_line(r) for r in res.records])
        walker = walking.Walker(cfg)
        for i, rec in enumerate(res.records):
            draw = walking.draw_run(5, i, cfg)
            self.assertEqual((rec.run, rec.seed, rec.load), (i, split_mix(5, i), draw.load))
            single = walker.walk(walking.WalkOptions(walking.ControllerKind.Nominal, load=draw.load, seed=draw.seed))
            self.assertEqual(walking.format_run_line(walking.to_run_record(single, draw)),
                             walking.format_run_line(rec))
        nominal = res.controllers["nominal"]
        self.assertEqual(nominal.successes, sum(r.success for r in res.records))
        self.assertAlmostEqual(summary["controllers"]["nominal"]["success_rate"], nominal.success_rate, places=12)


if __name__ == "__main__":
    unittest.main()
