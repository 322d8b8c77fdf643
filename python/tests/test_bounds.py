"""rcbf.walking uncertainty bounds of the experiment (bounds_rabbit.hpp) from Python: BoundsSettings, and a small
estimate_rabbit_bounds run (2 loads, 1 walk each) whose one- and two-sided fits are compared with each other and
with the projection method, and written / read back as a bounds file."""
import os
import tempfile
import unittest

import numpy as np

import rcbf.control as control
import rcbf.walking as walking

CONFIG = "config/experiment.yaml"


def files_present():
    if not os.path.exists(walking.resolve_path(CONFIG)):
        return False
    cfg = walking.load_experiment_config(walking.resolve_path(CONFIG))
    return all(os.path.exists(walking.resolve_path(p)) for p in cfg.gaits.files)


def tightening(d1, d2):
    return np.asarray(d1) / (1.0 - np.asarray(d2))


class Settings(unittest.TestCase):
    def test_defaults_and_validation(self):
        s = walking.BoundsSettings()
        self.assertEqual(s.method, walking.BoundsMethod.Samples)
        self.assertEqual((s.max_delta2, s.two_sided, s.robust_passes), (0.9, False, 2))
        s.validate()
        for field, value, name in [("max_delta2", 1.0, "--max-delta2"), ("robust_passes", 11, "--robust-passes"),
                                   ("margin", 0.9, "--margin")]:
            bad = walking.BoundsSettings()
            setattr(bad, field, value)
            with self.assertRaises(ValueError) as ctx:
                bad.validate()
            self.assertIn(name, str(ctx.exception))


@unittest.skipUnless(files_present(), "config or gait files not in the source tree")
class SmallEstimate(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.config = walking.load_experiment_config(walking.resolve_path(CONFIG))
        s = walking.BoundsSettings()
        s.load_steps, s.walks_per_load, s.robust_passes, s.margin = 1, 1, 0, 1.25
        cls.settings = s
        cls.one = walking.estimate_rabbit_bounds(cls.config, s)
        s2 = walking.BoundsSettings()
        s2.load_steps, s2.walks_per_load, s2.robust_passes, s2.margin, s2.two_sided = 1, 1, 0, 1.25, True
        cls.two = walking.estimate_rabbit_bounds(cls.config, s2)

    def test_one_and_two_sided_fits(self):
        one, two = self.one, self.two
        self.assertEqual(list(one.loads), [0.0, 15.0])
        self.assertGreater(one.n_states, 100)
        # Without robust passes both fits see the same walks: same samples, same state-only CLF bounds.
        self.assertEqual(one.n_states, two.n_states)
        self.assertEqual(one.raw.delta_H_max, two.raw.delta_H_max)
        self.assertEqual(one.raw.delta_G_max, two.raw.delta_G_max)
        self.assertGreater(one.raw.delta_H_max, 0.0)
        for f in (one, two):
            r, b = f.raw, f.bounds
            self.assertEqual((r.barrier_delta1.size, r.constraint_delta1.size), (3, 3))
            self.assertTrue(np.all(r.barrier_delta2 <= 0.9) and np.all(r.constraint_delta2 <= 0.9))
            self.assertTrue(np.all(r.barrier_delta1 >= 0) and np.all(r.constraint_delta1 >= 0))
            self.assertAlmostEqual(b.delta_H_max, 1.25 * r.delta_H_max, places=10)
            np.testing.assert_allclose(b.constraint_delta1, 1.25 * r.constraint_delta1, rtol=1e-14)
            np.testing.assert_allclose(b.barrier_delta2, np.minimum(1.25 * r.barrier_delta2, 0.9), rtol=1e-14)
        # |error| >= error: every pair that covers the two-sided samples covers the one-sided ones, so the
        # two-sided tightening is never smaller (up to the fit's grid: 2 * 0.9 / 400^2 in Delta_2).
        for d in ("barrier", "constraint"):
            t1 = tightening(getattr(one.raw, d + "_delta1"), getattr(one.raw, d + "_delta2"))
            t2 = tightening(getattr(two.raw, d + "_delta1"), getattr(two.raw, d + "_delta2"))
            self.assertTrue(np.all(t2 >= t1 - 1e-3 * (1 + t1)), (d, t1, t2))
        # The two-sided contact rows need a bound the one-sided ones do not (a load that adds to the normal
        # force is not assumed to remove it).
        self.assertGreater((tightening(two.raw.constraint_delta1, two.raw.constraint_delta2)
                            - tightening(one.raw.constraint_delta1, one.raw.constraint_delta2)).max(), 1.0)

    def test_projection_is_more_conservative_on_contact_rows(self):
        s = walking.BoundsSettings()
        s.load_steps, s.walks_per_load, s.robust_passes, s.margin = 1, 1, 0, 1.25
        s.method = walking.BoundsMethod.Projection
        proj = walking.estimate_rabbit_bounds(self.config, s)
        self.assertEqual(proj.n_states, self.two.n_states)
        self.assertEqual(proj.raw.delta_H_max, self.two.raw.delta_H_max)
        self.assertTrue(np.all(tightening(proj.raw.constraint_delta1, proj.raw.constraint_delta2)
                               > tightening(self.two.raw.constraint_delta1, self.two.raw.constraint_delta2)))

    def test_bounds_file_round_trip(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bounds.yaml")
            with open(path, "w") as f:
                f.write(walking.bounds_to_yaml(self.one))
            back = walking.load_bounds_file(path)
        for a, b in [(back.bounds, self.one.bounds), (back.raw, self.one.raw)]:
            self.assertAlmostEqual(a.delta_H_max, b.delta_H_max, places=12)
            np.testing.assert_allclose(a.barrier_delta1, b.barrier_delta1, rtol=1e-12)
            np.testing.assert_allclose(a.constraint_delta2, b.constraint_delta2, rtol=1e-12)
        self.assertEqual(list(back.loads), [0.0, 15.0])
        # The file's bounds drive a robust controller of the model's size.
        dims = control.Dimensions(n_state=10, n_outputs=4, n_barriers=3, n_constraints=3)
        walking.bounds_for(back, dims).validate(dims)


if __name__ == "__main__":
    unittest.main()
