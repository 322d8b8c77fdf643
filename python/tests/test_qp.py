"""rcbf.qp from Python: hand-solved QPs, KKT recomputed in numpy, Farkas certificates, bad input."""
import unittest

import numpy as np

import rcbf.qp as qp

INF = qp.INF


def kkt_residuals(prob, res):
    """Stationarity, primal feasibility, sign and complementarity errors recomputed from the raw data."""
    x, y, z = res.x, res.y, res.z
    n = prob.n
    w = res.w if res.w.size else np.zeros(n)
    A = prob.A.reshape(prob.p, n)
    C = prob.C.reshape(prob.m, n)
    stat = prob.H @ x + prob.g + A.T @ y + C.T @ z + w
    Cx = C @ x
    prim = [np.abs(A @ x - prob.b).max(initial=0.0),
            np.maximum(prob.l - Cx, 0).max(initial=0.0), np.maximum(Cx - prob.u, 0).max(initial=0.0)]
    lb = prob.lb if prob.lb.size else -np.full(n, INF)
    ub = prob.ub if prob.ub.size else np.full(n, INF)
    prim += [np.maximum(lb - x, 0).max(initial=0.0), np.maximum(x - ub, 0).max(initial=0.0)]
    # z_i > 0 only on an active upper side, z_i < 0 only on an active lower side (same for w and the bounds).
    comp = np.concatenate([np.maximum(z, 0) * np.abs(prob.u - Cx) if prob.m else [],
                           np.maximum(-z, 0) * np.abs(Cx - prob.l) if prob.m else [],
                           np.maximum(w, 0) * np.where(np.isfinite(ub), np.abs(ub - x), 1.0) * (w > 0),
                           np.maximum(-w, 0) * np.where(np.isfinite(lb), np.abs(x - lb), 1.0) * (w < 0)])
    comp = np.nan_to_num(comp, nan=0.0, posinf=1e300)
    return np.abs(stat).max(), max(prim), (comp.max() if comp.size else 0.0)


class HandSolved(unittest.TestCase):
    def test_unconstrained(self):
        H = np.array([[4.0, 1.0], [1.0, 3.0]])
        g = np.array([1.0, -2.0])
        res = qp.solve(qp.Problem(H, g))
        self.assertEqual(res.status, qp.Status.Solved)
        np.testing.assert_allclose(res.x, np.linalg.solve(H, -g), rtol=0, atol=1e-14)
        self.assertAlmostEqual(res.objective, -0.5 * g @ np.linalg.solve(H, g), places=14)

    def test_one_inequality(self):
        # min 1/2 |x|^2 - x1 - x2  s.t. x1 + x2 <= 1:  x = (0.5, 0.5), z = 0.5 (upper side active).
        prob = qp.Problem(np.eye(2), np.array([-1.0, -1.0]), C=np.array([[1.0, 1.0]]), l=np.array([-INF]),
                          u=np.array([1.0]))
        res = qp.solve(prob)
        self.assertEqual(res.status, qp.Status.Solved)
        np.testing.assert_allclose(res.x, [0.5, 0.5], atol=1e-14)
        np.testing.assert_allclose(res.z, [0.5], atol=1e-14)
        self.assertEqual(res.active_set, [0])
        self.assertAlmostEqual(res.objective, 0.25 - 1.0, places=14)

    def test_equality_row_and_bound(self):
        # + x1 - x2 = 0.2 and x1 <= 0.55: x = (0.55, 0.35), y = -0.65, w1 = 1.1 (bound active), row inactive.
        prob = qp.Problem(np.eye(2), np.array([-1.0, -1.0]), A=np.array([[1.0, -1.0]]), b=np.array([0.2]),
                          C=np.array([[1.0, 1.0]]), l=np.array([-INF]), u=np.array([1.0]),
                          lb=np.array([-INF, -INF]), ub=np.array([0.55, INF]))
        res = qp.solve(prob)
        self.assertEqual(res.status, qp.Status.Solved)
        np.testing.assert_allclose(res.x, [0.55, 0.35], atol=1e-14)
        np.testing.assert_allclose(res.y, [-0.65], atol=1e-14)
        np.testing.assert_allclose(res.z, [0.0], atol=1e-14)
        np.testing.assert_allclose(res.w, [1.1, 0.0], atol=1e-14)
        self.assertEqual(res.active_set, [1])  # bound j = 0 is encoded as m + j

    def test_equality_and_row(self):
        # x1 - x2 = 0.2 with x1 + x2 <= 1 active: x = (0.6, 0.4), y = -0.1, z = 0.5.
        prob = qp.Problem(np.eye(2), np.array([-1.0, -1.0]), A=np.array([[1.0, -1.0]]), b=np.array([0.2]),
                          C=np.array([[1.0, 1.0]]), l=np.array([-INF]), u=np.array([1.0]))
        res = qp.solve(prob)
        np.testing.assert_allclose(res.x, [0.6, 0.4], atol=1e-14)
        np.testing.assert_allclose(res.y, [-0.1], atol=1e-14)
        np.testing.assert_allclose(res.z, [0.5], atol=1e-14)

    def test_lower_side_multiplier_is_negative(self):
        # min 1/2 x^2 + 2x  s.t. -1 <= x <= 1: x = -1 on the lower side, z = -(x + 2) = -1.
        prob = qp.Problem(np.eye(1), np.array([2.0]), C=np.eye(1), l=np.array([-1.0]), u=np.array([1.0]))
        res = qp.solve(prob)
        np.testing.assert_allclose(res.x, [-1.0], atol=1e-15)
        np.testing.assert_allclose(res.z, [-1.0], atol=1e-15)


class RandomKkt(unittest.TestCase):
    def test_random_bench_problems_satisfy_kkt(self):
        rng = qp.Lcg(7)
        for n, m in [(3, 5), (6, 10), (10, 20), (15, 40)]:
            for _ in range(10):
                prob = qp.random_bench_problem(rng, n, m)
                res = qp.solve(prob)
                self.assertEqual(res.status, qp.Status.Solved)
                stat, prim, comp = kkt_residuals(prob, res)
                scale = 1.0 + np.abs(prob.g).max()
                self.assertLess(stat, 1e-9 * scale)
                self.assertLess(prim, 1e-9 * scale)
                self.assertLess(comp, 1e-8 * scale)
                # The unconstrained minimiser violates some row, so some row is active (as documented).
                self.assertGreater(len(res.active_set), 0)
                # The reported objective is 1/2 x'Hx + g'x at the returned x.
                f = lambda v: 0.5 * v @ prob.H @ v + prob.g @ v
                self.assertAlmostEqual(res.objective, f(res.x), delta=1e-9 * (1 + abs(res.objective)))

    def test_lcg_stream_is_fixed(self):
        # Knuth MMIX LCG, seeded as in random.hpp: state = seed * 2862933555777941757 + 3037000493 (mod 2^64).
        mask = (1 << 64) - 1
        state = (5 * 2862933555777941757 + 3037000493) & mask
        rng = qp.Lcg(5)
        for _ in range(5):
            state = (state * 6364136223846793005 + 1442695040888963407) & mask
            self.assertEqual(rng.next(), state)

    def test_warm_start_reuses_active_set(self):
        prob = qp.random_bench_problem(qp.Lcg(3), 8, 16)
        solver = qp.Solver()
        solver.setup(8, 0, 16, False)
        first = solver.solve(prob)
        second = solver.solve(prob)
        np.testing.assert_allclose(second.x, first.x, atol=1e-12)
        self.assertEqual(sorted(second.active_set), sorted(first.active_set))
        self.assertLessEqual(second.iterations, first.iterations)
        np.testing.assert_allclose(solver.result().x, second.x, atol=0)

    def test_kernels_agree(self):
        self.assertTrue(qp.kernel_available(qp.Kernel.GENERIC))
        self.assertEqual(qp.Solver(qp.Kernel.GENERIC).kernel, qp.Kernel.GENERIC)
        self.assertNotEqual(qp.Solver().kernel, qp.Kernel.AUTO)
        self.assertEqual(qp.Solver().kernel, qp.auto_kernel())
        best = qp.auto_kernel()
        qp.set_default_kernel(qp.Kernel.GENERIC)  # what RCBF_QP_KERNEL=generic does at import
        try:
            self.assertEqual(qp.auto_kernel(), qp.Kernel.GENERIC)
            self.assertEqual(qp.Solver().kernel, qp.Kernel.GENERIC)
        finally:
            qp.set_default_kernel(qp.Kernel.AUTO)
        self.assertEqual(qp.auto_kernel(), best)
        self.assertEqual(qp.Settings().kernel, qp.Kernel.AUTO)
        if not qp.kernel_available(qp.Kernel.AVX2_FMA):
            with self.assertRaises(ValueError):
                qp.Solver(qp.Kernel.AVX2_FMA)
            return
        rng = qp.Lcg(11)
        generic, avx2 = qp.Solver(qp.Kernel.GENERIC), qp.Solver(qp.Kernel.AVX2_FMA)
        self.assertEqual(avx2.kernel, qp.Kernel.AVX2_FMA)
        for _ in range(20):
            prob = qp.random_bench_problem(rng, 10, 20)
            a, b = generic.solve(prob), avx2.solve(prob)
            self.assertEqual((a.status, b.status), (qp.Status.Solved, qp.Status.Solved))
            np.testing.assert_allclose(b.x, a.x, rtol=0, atol=1e-9 * (1 + np.abs(a.x).max()))
            self.assertEqual(sorted(a.active_set), sorted(b.active_set))


class Failures(unittest.TestCase):
    def test_infeasible_has_farkas_certificate(self):
        # x1 + x2 >= 2 and x1 + x2 <= 1 (two rows), and x1 - x2 = 0.
        A = np.array([[1.0, -1.0]])
        b = np.array([0.0])
        C = np.array([[1.0, 1.0], [1.0, 1.0]])
        l = np.array([2.0, -INF])
        u = np.array([INF, 1.0])
        res = qp.solve(qp.Problem(np.eye(2), np.zeros(2), A=A, b=b, C=C, l=l, u=u))
        self.assertEqual(res.status, qp.Status.PrimalInfeasible)
        cert = res.certificate
        self.assertEqual(cert.size, 1 + 2 + 2)
        y, z, w = cert[:1], cert[1:3], cert[3:]
        np.testing.assert_allclose(A.T @ y + C.T @ z + w, 0.0, atol=1e-12)
        zp, zm = np.maximum(z, 0), np.maximum(-z, 0)
        self.assertTrue(np.all(zp[~np.isfinite(u)] == 0) and np.all(zm[~np.isfinite(l)] == 0))
        gap = b @ y + np.sum(np.where(zp > 0, zp * np.where(np.isfinite(u), u, 0), 0)) \
            - np.sum(np.where(zm > 0, zm * np.where(np.isfinite(l), l, 0), 0))
        self.assertLess(gap, -1e-9)

    def test_nonconvex(self):
        res = qp.solve(qp.Problem(np.diag([1.0, -1.0]), np.zeros(2)))
        self.assertEqual(res.status, qp.Status.NonConvex)
        self.assertEqual(str(res.status), "non_convex")

    def test_invalid_input_names_the_field(self):
        prob = qp.Problem(np.eye(2), np.zeros(2), C=np.ones((1, 2)), l=np.array([1.0]), u=np.array([0.0]))
        msg = qp.validate(prob)
        self.assertIsNotNone(msg)
        self.assertIn("l", msg)
        res = qp.solve(prob)
        self.assertEqual(res.status, qp.Status.InvalidInput)
        self.assertEqual(res.message, msg)
        self.assertIsNone(qp.validate(qp.Problem(np.eye(2), np.zeros(2))))

    def test_settings_iteration_limit(self):
        prob = qp.random_bench_problem(qp.Lcg(11), 10, 30)
        full = qp.solve(prob)
        self.assertGreater(full.iterations, 1)
        s = qp.Settings()
        s.max_iterations = 1
        s.warm_start = False
        res = qp.solve(prob, s)
        self.assertEqual(res.status, qp.Status.MaxIterations)


if __name__ == "__main__":
    unittest.main()
