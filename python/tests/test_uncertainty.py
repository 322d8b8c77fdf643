"""rcbf.control row bounds fitted to closed-loop samples (fit_row_bound, SampleEstimator): the fit against a
brute-force numpy grid over Delta_2, and the estimator on a Python double integrator against the bounds derived
by hand."""
import unittest

import numpy as np

import rcbf.control as control

GRID = 400 ** 2  # the C++ fit: 400 coarse points, then 400 around the best, so 2 max_delta2 / 400^2 apart at worst


def brute_force_fit(error, rate, max_delta2):
    """argmin over a uniform Delta_2 grid of Delta_1 / (1 - Delta_2), Delta_1 = max(0, max_i error_i - Delta_2
    rate_i); np.argmin takes the first (smallest Delta_2) of equal values."""
    error, rate = np.asarray(error, float), np.asarray(rate, float)
    d2 = np.linspace(0.0, max_delta2, GRID)
    d1 = np.concatenate([np.maximum(0.0, (error[None, :] - c[:, None] * rate[None, :]).max(axis=1))
                         for c in np.array_split(d2, 64)])
    t = d1 / (1.0 - d2)
    i = int(np.argmin(t))
    return d1[i], d2[i], t[i]


def tightening(error, rate, d2):
    return max(0.0, np.max(np.asarray(error) - d2 * np.asarray(rate))) / (1.0 - d2)


class FitRowBound(unittest.TestCase):
    def check_against_brute_force(self, error, rate, max_delta2):
        d1, d2 = control.fit_row_bound(error, rate, max_delta2)
        b1, b2, bt = brute_force_fit(error, rate, max_delta2)
        tol = 2 * max_delta2 / 400 ** 2
        self.assertTrue(0.0 <= d2 <= max_delta2)
        # Delta_1 is the least one that covers every sample at this Delta_2.
        self.assertAlmostEqual(d1, max(0.0, np.max(error - d2 * rate)), places=12)
        self.assertTrue(np.all(error <= d1 + d2 * rate + 1e-12))
        self.assertLessEqual(abs(d2 - b2), tol)
        # Same tightening as the brute force up to the slope of the objective over one grid spacing.
        slope = (np.max(rate) + bt) / (1.0 - max_delta2)
        self.assertLessEqual(abs(d1 / (1.0 - d2) - bt), slope * tol)
        return d1, d2, b2

    def test_interior_optimum_random_data(self):
        rng = np.random.default_rng(7)
        for trial in range(3):
            rate = rng.uniform(0.0, 10.0, 60)
            error = 0.3 + 0.35 * rate * rng.uniform(0.0, 1.0, 60) + rng.normal(0.0, 0.05, 60)
            _, d2, b2 = self.check_against_brute_force(error, rate, 0.9)
            self.assertGreater(b2, 0.01)  # interior: the brute force is not at either end
            self.assertLess(b2, 0.89)

    def test_two_points_closed_form(self):
        # (rate, error) = (0, 1), (10, 5): max(1, 5 - 10 D2) / (1 - D2) falls until D2 = 0.4, then rises.
        error, rate = np.array([1.0, 5.0]), np.array([0.0, 10.0])
        d1, d2, _ = self.check_against_brute_force(error, rate, 0.9)
        self.assertAlmostEqual(d2, 0.4, delta=2 * 0.9 / 400 ** 2)
        self.assertAlmostEqual(d1 / (1 - d2), 1.0 / 0.6, delta=1e-4)

    def test_pure_scaling_ties_go_to_the_smaller_delta2(self):
        # error = 0.2 rate: zero tightening for every Delta_2 >= 0.2; the fit takes the smallest of them.
        rate = np.linspace(0.5, 8.0, 16)
        d1, d2, b2 = self.check_against_brute_force(0.2 * rate, rate, 0.9)
        self.assertEqual(d1, 0.0)
        self.assertAlmostEqual(d2, 0.2, delta=2 * 0.9 / 400 ** 2)
        self.assertGreaterEqual(d2, 0.2 - 1e-15)
        # No error on the worsening side at all: (0, 0) exactly.
        self.assertEqual(control.fit_row_bound(-0.2 * rate, rate, 0.9), (0.0, 0.0))

    def test_cap_is_a_boundary_optimum(self):
        # error = 0.01 + 0.95 rate: the tightening falls all the way to the cap 0.5.
        rate = np.linspace(0.0, 10.0, 11)
        error = 0.01 + 0.95 * rate
        d1, d2 = control.fit_row_bound(error, rate, 0.5)
        self.assertEqual(d2, 0.5)
        self.assertAlmostEqual(d1, 0.01 + 0.45 * 10.0, places=12)
        b1, b2, _ = brute_force_fit(error, rate, 0.5)
        self.assertEqual(b2, 0.5)

    def test_bad_input(self):
        for args in [([1.0], [1.0, 2.0], 0.5), ([], [], 0.5), ([1.0], [-1.0], 0.5), ([1.0], [1.0], 1.0),
                     ([float("nan")], [1.0], 0.5)]:
            with self.assertRaises(ValueError):
                control.fit_row_bound(*args)


class Oscillator(control.AffineSystem):
    """m p'' = u - k p - c v, x = [p, v]; output y = p; barrier h = v_max - v (h' = -v'); constraint row
    acceleration <= a_max, i.e. Acu u <= bcu with Acu = 1/m, bcu = a_max + (k p + c v) / m."""

    def __init__(self, m, k, c=0.4, v_max=2.0, a_max=1.5):
        super().__init__()
        self.m, self.k, self.c, self.v_max, self.a_max = m, k, c, v_max, a_max

    def dimensions(self):
        return control.Dimensions(n_state=2, n_outputs=1, n_barriers=1, n_constraints=1)

    def evaluate(self, x, out):
        p, v = x
        drift = -(self.k * p + self.c * v) / self.m
        out.y[0], out.dy[0] = p, v
        out.Lf2y[0], out.LgLfy[0, 0] = drift, 1.0 / self.m
        out.h[0], out.Lfh[0], out.Lgh[0, 0] = self.v_max - v, -drift, -1.0 / self.m
        out.Acu[0, 0], out.bcu[0] = 1.0 / self.m, self.a_max - drift

    def rates(self, x, u):
        """(barrier h', constraint row A u - b) at (x, u), by hand."""
        p, v = x
        acc = (u - self.k * p - self.c * v) / self.m
        return -acc, acc - self.a_max


def samples(n, seed):
    rng = np.random.default_rng(seed)
    xs = np.column_stack([rng.uniform(-1.0, 1.0, n), rng.uniform(-1.5, 1.5, n)])
    us = rng.uniform(-3.0, 3.0, n)
    return [control.InputSample(x, np.array([u])) for x, u in zip(xs, us)]


class SampleEstimatorOnOscillator(unittest.TestCase):
    def test_bounds_against_hand_derivation(self):
        nominal = Oscillator(1.0, 2.0)
        truths = [Oscillator(1.25, 2.5), Oscillator(1.5, 1.6)]
        data = samples(40, 11)
        est = control.SampleEstimator(nominal.dimensions())
        est.add(nominal, truths, data[:25])
        est.add(nominal, truths, data[25:])  # two families = one over all samples
        self.assertEqual(est.samples(), 40)
        settings = control.SampleEstimatorSettings(margin=1.5, max_delta2=0.8)
        res = est.estimate(settings)
        self.assertEqual((res.n_states, res.n_models), (40, 2))
        # eq. (24) with L = 1/m: Delta_1 = (k - k_t) p / m_t, Delta_2 = m / m_t - 1.
        dH = max(abs(2.0 - t.k) * abs(s.x[0]) / t.m for s in data for t in truths)
        self.assertAlmostEqual(res.raw.delta_H_max, dH, places=12)
        self.assertAlmostEqual(res.raw.delta_G_max, 1.0 - 1.0 / 1.5, places=12)
        self.assertAlmostEqual(res.bounds.delta_H_max, 1.5 * dH, places=12)
        # Rows: worsening-side errors by hand (barrier: nominal h' minus true h'; row: true minus nominal).
        eb, rb, ec, rc = [], [], [], []
        for s in data:
            nb, nc = nominal.rates(s.x, s.u[0])
            for t in truths:
                tb, tc = t.rates(s.x, s.u[0])
                eb.append(nb - tb), rb.append(abs(nb)), ec.append(tc - nc), rc.append(abs(nc))
        for err, rate, d1, d2 in [(eb, rb, res.raw.barrier_delta1[0], res.raw.barrier_delta2[0]),
                                  (ec, rc, res.raw.constraint_delta1[0], res.raw.constraint_delta2[0])]:
            err, rate = np.array(err), np.array(rate)
            self.assertTrue(np.all(err <= d1 + d2 * rate + 1e-12))
            b1, b2, bt = brute_force_fit(err, rate, 0.8)
            self.assertLessEqual(abs(d2 - b2), 2 * 0.8 / 400 ** 2)
            self.assertLessEqual(abs(tightening(err, rate, d2) - bt), 1e-3 * (1 + bt))
        np.testing.assert_allclose(res.bounds.barrier_delta1, 1.5 * res.raw.barrier_delta1, rtol=1e-14)
        np.testing.assert_allclose(res.bounds.constraint_delta2,
                                   np.minimum(1.5 * res.raw.constraint_delta2, 0.8), rtol=1e-14)
        # One call over all samples gives the same bounds.
        one = control.estimate_uncertainty_from_samples(nominal, truths, data, settings)
        np.testing.assert_allclose(one.raw.barrier_delta1, res.raw.barrier_delta1, rtol=0, atol=0)
        np.testing.assert_allclose(one.raw.constraint_delta2, res.raw.constraint_delta2, rtol=0, atol=0)

    def test_heavier_plant_one_sided_vs_two_sided(self):
        # Same spring, heavier truths m_t = 1.25, 1.5 and a_max = 0: both rates scale by m / m_t, so with
        # nu = nominal rate: barrier error nu - nu_t = (1 - m/m_t) nu, row error nu_t - nu = -(1 - m/m_t) nu.
        # Samples that all accelerate (u > k p + c v: barrier nu < 0, row nu > 0) have both errors < 0: the
        # one-sided fit is (0, 0) (a heavier robot accelerates less, which only helps both rows); the two-sided
        # fit is Delta_2 = 1 - 1/1.5 = 1/3, Delta_1 = 0 (eq. 51).
        nominal = Oscillator(1.0, 2.0, a_max=0.0)
        truths = [Oscillator(1.25, 2.0, a_max=0.0), Oscillator(1.5, 2.0, a_max=0.0)]
        rng = np.random.default_rng(5)
        data = []
        for _ in range(30):
            x = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1)])
            u = 2.0 * x[0] + 0.4 * x[1] + rng.uniform(0.1, 3.0)
            data.append(control.InputSample(x, np.array([u])))
        one = control.estimate_uncertainty_from_samples(nominal, truths, data,
                                                        control.SampleEstimatorSettings(margin=1.0))
        for v in (one.raw.barrier_delta1, one.raw.barrier_delta2, one.raw.constraint_delta1,
                  one.raw.constraint_delta2):
            self.assertEqual(v[0], 0.0)
        two = control.estimate_uncertainty_from_samples(
            nominal, truths, data, control.SampleEstimatorSettings(margin=1.0, one_sided=False))
        tol = 2 * 0.9 / 400 ** 2
        for d1, d2 in [(two.raw.barrier_delta1[0], two.raw.barrier_delta2[0]),
                       (two.raw.constraint_delta1[0], two.raw.constraint_delta2[0])]:
            self.assertAlmostEqual(d2, 1.0 / 3.0, delta=tol)
            self.assertGreaterEqual(d2, 1.0 / 3.0 - 1e-12)  # no Delta_2 below 1/3 covers the samples with D1 = 0
            self.assertEqual(d1, 0.0)
        self.assertAlmostEqual(two.raw.delta_G_max, 1.0 / 3.0, places=12)
        self.assertAlmostEqual(two.raw.delta_H_max, 0.0, places=14)

    def test_bad_samples(self):
        nominal = Oscillator(1.0, 2.0)
        est = control.SampleEstimator(nominal.dimensions())
        with self.assertRaises(ValueError):
            est.estimate()  # no samples yet
        with self.assertRaises(ValueError):
            est.add(nominal, [Oscillator(1.2, 2.0)], [control.InputSample(np.zeros(3), np.zeros(1))])
        with self.assertRaises(ValueError):
            est.add(nominal, [], samples(3, 1))
        est.add(nominal, [Oscillator(1.2, 2.0)], samples(3, 1))
        with self.assertRaises(ValueError):
            est.estimate(control.SampleEstimatorSettings(margin=0.5))


if __name__ == "__main__":
    unittest.main()
