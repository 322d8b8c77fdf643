"""rcbf.control from Python: a system written in Python (AffineSystem subclass) driven by the C++ controllers,
checked against closed forms and an independent active-set solution in numpy."""
import itertools
import unittest

import numpy as np

import rcbf.control as control
import rcbf.qp as qp
import rcbf.walking as walking
import rcbf.model as model

SQ3 = np.sqrt(3.0)


class Arm(control.AffineSystem):
    """Two-DOF mechanical system M q'' + K q + Dd q' = u; outputs y = q - q_ref; optional position barrier
    g = q_max - q0 >= 0 (eq. 20) and one constraint row u0 + u1 <= 3."""

    def __init__(self, M, barrier=False, constraint=False, gamma_b=10.0, q_max=0.5):
        super().__init__()
        self.M = np.asarray(M, float)
        self.K = np.diag([4.0, 2.0])
        self.Dd = np.array([[0.5, 0.1], [0.1, 0.3]])
        self.q_ref = np.array([0.1, -0.2])
        self.nb = 1 if barrier else 0
        self.k = 1 if constraint else 0
        self.gamma_b = gamma_b
        self.q_max = q_max

    def dimensions(self):
        return control.Dimensions(n_state=4, n_outputs=2, n_barriers=self.nb, n_constraints=self.k)

    def evaluate(self, x, out):
        q, dq = x[:2], x[2:]
        Minv = np.linalg.inv(self.M)
        c = self.K @ q + self.Dd @ dq
        out.y[:] = q - self.q_ref
        out.dy[:] = dq
        out.Lf2y[:] = -Minv @ c
        out.LgLfy[:, :] = Minv
        if self.nb:
            pb = control.position_barrier(self.gamma_b, self.q_max - q[0], -dq[0], (Minv @ c)[0])
            out.h[0] = pb.h
            out.Lfh[0] = pb.Lfh
            out.Lgh[0, :] = -Minv[0]
        if self.k:
            out.Acu[0, :] = [1.0, 1.0]
            out.bcu[0] = 3.0


def clf_numpy(eta, eps, m=2):
    P = np.block([[SQ3 * np.eye(m), np.eye(m)], [np.eye(m), SQ3 * np.eye(m)]])
    S = np.diag(np.concatenate([np.full(m, 1 / eps), np.ones(m)]))
    Pe = S @ P @ S
    F = np.block([[np.zeros((m, m)), np.eye(m)], [np.zeros((m, 2 * m))]])
    G = np.vstack([np.zeros((m, m)), np.eye(m)])
    c3 = 1.0 / np.linalg.eigvalsh(P).max()
    V = eta @ Pe @ eta
    LfV = eta @ (F.T @ Pe + Pe @ F) @ eta
    LgV = 2 * eta @ Pe @ G
    return V, LfV + c3 / eps * V, LgV, Pe, G


def active_set_qp(H, g, A, b):
    """min 1/2 z'Hz + g'z s.t. A z <= b by enumerating active sets (tiny problems only)."""
    best = None
    for r in range(len(b) + 1):
        for act in itertools.combinations(range(len(b)), r):
            act = list(act)
            Aa = A[act]
            K = np.block([[H, Aa.T], [Aa, np.zeros((r, r))]])
            try:
                sol = np.linalg.solve(K, np.concatenate([-g, b[act]]))
            except np.linalg.LinAlgError:
                continue
            z, lam = sol[:len(g)], sol[len(g):]
            if np.all(A @ z <= b + 1e-10) and np.all(lam >= -1e-10):
                f = 0.5 * z @ H @ z + g @ z
                if best is None or f < best[0]:
                    best = (f, z)
    return best[1]


X0 = np.array([0.35, 0.2, 0.8, -0.6])
M0 = np.array([[2.0, 0.3], [0.3, 1.0]])


class ClfMath(unittest.TestCase):
    def test_care_identity_weight(self):
        m = 2
        care = control.solve_care(control.transverse_F(m), control.transverse_G(m), np.eye(2 * m))
        P = np.block([[SQ3 * np.eye(m), np.eye(m)], [np.eye(m), SQ3 * np.eye(m)]])
        np.testing.assert_allclose(care.P, P, atol=1e-12)
        clf = control.make_res_clf(m, 0.2)
        self.assertAlmostEqual(clf.c3, 1.0 / (SQ3 + 1.0), places=12)
        eta = np.array([0.1, -0.3, 0.5, 0.2])
        V, psi0, LgV, Pe, G = clf_numpy(eta, 0.2)
        np.testing.assert_allclose(clf.P_eps, Pe, atol=1e-10)
        t = control.evaluate_clf(clf, eta, 0.7)
        self.assertAlmostEqual(t.V, V, places=10)
        self.assertAlmostEqual(t.psi0, psi0, places=9)
        np.testing.assert_allclose(t.LgV, LgV, atol=1e-10)
        self.assertAlmostEqual(t.psi0_max, psi0 + 2 * np.linalg.norm(G.T @ Pe @ eta) * 0.7, places=9)

    def test_bad_input_is_value_error(self):
        with self.assertRaises(ValueError):
            control.make_res_clf(2, 1.5)
        s = control.ControllerSettings()
        s.eps = 1.5
        with self.assertRaises(ValueError) as ctx:
            control.Controller(Arm(M0).dimensions(), s)
        self.assertIn("eps", str(ctx.exception))


class NominalController(unittest.TestCase):
    def settings(self, **kw):
        s = control.ControllerSettings()
        s.eps = 0.2
        s.p = 50.0
        for k, v in kw.items():
            setattr(s, k, v)
        return s

    def test_clf_qp_closed_form(self):
        # Without barriers: mu = -psi0 LgV' / (|LgV|^2 + 1/p) when psi0 > 0, u = u* + L^-1 mu.
        arm = Arm(M0)
        ctrl = control.Controller(arm.dimensions(), self.settings())
        terms = arm.terms(X0)
        res = ctrl.compute(terms)
        self.assertEqual(res.status, qp.Status.Solved)
        eta = np.concatenate([terms.y, terms.dy])
        V, psi0, LgV, _, _ = clf_numpy(eta, 0.2)
        self.assertGreater(psi0, 0)
        mu = -psi0 * LgV / (LgV @ LgV + 1 / 50.0)
        L = terms.LgLfy
        u_star = -np.linalg.solve(L, terms.Lf2y)
        np.testing.assert_allclose(res.u_star, u_star, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(res.mu, mu, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(res.u, u_star + np.linalg.solve(L, mu), rtol=1e-9, atol=1e-9)
        self.assertAlmostEqual(res.V, V, delta=1e-10 * V)
        self.assertAlmostEqual(res.d[0], psi0 + LgV @ mu, delta=1e-9 * psi0)
        self.assertEqual(res.fallback, control.Fallback.None_)

    def test_python_system_equals_terms_path(self):
        # compute(system, x) calls the Python evaluate() from C++; it must give the same step as compute(terms).
        arm = Arm(M0, barrier=True, constraint=True)
        s = self.settings(u_min=np.array([-5.0, -5.0]), u_max=np.array([5.0, 5.0]))
        a = control.Controller(arm.dimensions(), s).compute(arm, X0)
        b = control.Controller(arm.dimensions(), s).compute(arm.terms(X0))
        np.testing.assert_allclose(a.u, b.u, rtol=0, atol=1e-12)
        np.testing.assert_allclose(a.barrier_margin, b.barrier_margin, rtol=0, atol=1e-12)

    def test_cbf_clf_qp_against_enumeration(self):
        # Decision z = [mu, d], cost mu'mu + p d^2; rows: psi0 + LgV mu - d <= 0 and the exponential barrier
        # -(Lfh + Lgh (u* + L^-1 mu)) <= gamma h, with the barrier active at this state.
        arm = Arm(M0, barrier=True, q_max=0.4)
        gamma = 3.0
        s = self.settings(barriers=[control.BarrierSettings(control.BarrierKind.Exponential, gamma)])
        terms = arm.terms(X0)
        eta = np.concatenate([terms.y, terms.dy])
        _, psi0, LgV, _, _ = clf_numpy(eta, 0.2)
        Linv = np.linalg.inv(terms.LgLfy)
        u_star = -Linv @ terms.Lf2y
        h, Lfh, Lgh = terms.h[0], terms.Lfh[0], terms.Lgh[0]
        H = np.diag([2.0, 2.0, 2 * 50.0])
        A = np.array([[*LgV, -1.0], [*(-Lgh @ Linv), 0.0]])
        b = np.array([-psi0, gamma * h + Lfh + Lgh @ u_star])
        z = active_set_qp(H, np.zeros(3), A, b)
        for viol in (True, False):
            s.viol = viol
            res = control.Controller(arm.dimensions(), s).compute(terms)
            np.testing.assert_allclose(res.mu, z[:2], rtol=1e-8, atol=1e-8)
            np.testing.assert_allclose(res.u, u_star + Linv @ z[:2], rtol=1e-8, atol=1e-8)
            hdot = Lfh + Lgh @ res.u
            self.assertAlmostEqual(res.barrier_margin[0], gamma * h + hdot, delta=1e-8)
            self.assertAlmostEqual(res.barrier_h[0], h, places=14)
            self.assertAlmostEqual(res.barrier_B[0], -h, places=14)
        self.assertLess(abs(A[1] @ z - b[1]), 1e-9)  # the barrier is the binding row here

    def test_constraint_row_and_input_bounds(self):
        arm = Arm(M0, constraint=True)
        s = self.settings(u_min=np.array([-1.0, -1.0]), u_max=np.array([1.0, 1.0]))
        res = control.Controller(arm.dimensions(), s).compute(arm, np.array([0.9, -0.8, 1.0, 0.5]))
        self.assertTrue(np.all(res.u >= -1.0 - 1e-12) and np.all(res.u <= 1.0 + 1e-12))
        np.testing.assert_allclose(res.input_margin, np.minimum(res.u + 1.0, 1.0 - res.u), atol=1e-12)
        self.assertAlmostEqual(res.constraint_value[0], res.u.sum() - 3.0, places=12)
        self.assertLessEqual(res.constraint_value[0], 1e-9)


class RobustController(unittest.TestCase):
    def test_zero_bounds_equal_nominal_with_summed_weight(self):
        # With zero bounds both robust CLF rows coincide, so d1 = d2 and p1 d1^2 + p2 d2^2 = (p1 + p2) d^2.
        arm = Arm(M0, barrier=True)
        nominal = control.ControllerSettings()
        nominal.p = 150.0
        robust = control.ControllerSettings()
        robust.mode = control.Mode.Robust
        robust.p1, robust.p2 = 100.0, 50.0
        dims = arm.dimensions()
        a = control.Controller(dims, nominal).compute(arm, X0)
        b = control.Controller(dims, robust, control.UncertaintyBounds.zero(dims)).compute(arm, X0)
        self.assertEqual(b.d.size, 2)
        np.testing.assert_allclose(b.u, a.u, rtol=1e-9, atol=1e-9)

    def test_robust_clf_rows_hold_in_the_worst_case(self):
        arm = Arm(M0)
        dims = arm.dimensions()
        s = control.ControllerSettings()
        s.mode = control.Mode.RobustClf
        s.eps = 0.2
        bounds = control.UncertaintyBounds.zero(dims)
        bounds.delta_H_max, bounds.delta_G_max = 0.8, 0.2
        res = control.Controller(dims, s, bounds).compute(arm, X0)
        terms = arm.terms(X0)
        eta = np.concatenate([terms.y, terms.dy])
        _, psi0, LgV, Pe, G = clf_numpy(eta, 0.2)
        psi0_max = psi0 + 2 * np.linalg.norm(G.T @ Pe @ eta) * 0.8
        rows = [psi0_max + (1 + 0.2) * LgV @ res.mu - res.d[0], psi0_max + (1 - 0.2) * LgV @ res.mu - res.d[1]]
        self.assertLessEqual(max(rows), 1e-8 * abs(psi0_max))


class Uncertainty(unittest.TestCase):
    def test_point_uncertainty_and_estimate(self):
        nominal, truth = Arm(M0), Arm(1.4 * M0 + np.diag([0.3, 0.0]))
        dims = nominal.dimensions()
        tn, tt = nominal.terms(X0), truth.terms(X0)
        pu = control.point_uncertainty(tn, tt, dims)
        Lt_Linv = tt.LgLfy @ np.linalg.inv(tn.LgLfy)
        np.testing.assert_allclose(pu.delta1, tt.Lf2y - Lt_Linv @ tn.Lf2y, atol=1e-12)
        np.testing.assert_allclose(pu.delta2, Lt_Linv - np.eye(2), atol=1e-12)
        states = [X0, np.array([-0.2, 0.1, 0.0, 1.0]), np.array([0.5, 0.5, -1.0, -1.0])]
        est_settings = control.EstimatorSettings()
        est_settings.margin = 1.5
        est = control.estimate_uncertainty(nominal, [truth], states, est_settings)
        d1, d2 = [], []
        for x in states:
            p = control.point_uncertainty(nominal.terms(x), truth.terms(x), dims)
            d1.append(np.linalg.norm(p.delta1))
            d2.append(np.linalg.norm(p.delta2, 2))
        self.assertAlmostEqual(est.raw.delta_H_max, max(d1), places=12)
        self.assertAlmostEqual(est.raw.delta_G_max, max(d2), places=12)
        self.assertAlmostEqual(est.bounds.delta_H_max, 1.5 * max(d1), places=12)
        self.assertEqual((est.n_states, est.n_models), (3, 1))


class FootHeight(walking.StanceBarrier):
    """A stance barrier written in Python: swing foot height h_f + c >= 0 as an eq. (20) row."""

    def __init__(self, clearance, gamma_b):
        super().__init__()
        self.c, self.gamma_b = clearance, gamma_b

    def count(self):
        return 1

    def name(self, i):
        return "foot_height"

    def evaluate(self, ctx, h, Lfh, Lgh):
        s = ctx.swing
        pb = control.position_barrier(self.gamma_b, s.r[1] + self.c, s.r_dot[1], (s.Jdot_dq - s.J @ s.Dinv_H)[1])
        h[0], Lfh[0] = pb.h, pb.Lfh
        Lgh[0, :] = (s.J @ s.Dinv_B)[1]


def make_gait(r):
    gait = walking.Gait()
    gait.alpha = np.array([[0.20, 0.15, 0.05, -0.10, -0.20, -0.25],
                           [-0.25, -0.20, -0.05, 0.10, 0.15, 0.20],
                           [0.30, 0.35, 0.50, 0.40, 0.30, 0.25],
                           [0.25, 0.30, 0.60, 0.50, 0.30, 0.30]])
    gait.phase = walking.make_phase_variable(r, -0.22, 0.22)
    return gait


class RabbitSystem(unittest.TestCase):
    """The C++ system RabbitControlModel through Python: its Lie derivatives against finite differences of its
    own outputs along the stance vector fields."""

    def test_lie_derivatives(self):
        r = walking.Rabbit.load(model.default_model_path())
        ws = walking.RabbitWorkspace(r)
        sys = walking.RabbitControlModel(r, make_gait(r))
        dims = sys.dimensions()
        self.assertEqual((dims.n_state, dims.n_outputs, dims.n_constraints), (10, 4, 3))
        x = np.array([0.1, -0.15, 0.35, 0.4, 0.05, -0.8, 1.1, 0.2, -0.5, 0.1])
        t = sys.terms(x)
        f, g = walking.stance_vector_fields(r, ws, x)

        def y(xx):
            return sys.terms(xx).y

        def dy(xx):
            return sys.terms(xx).dy

        step = 1e-6
        Jy = np.stack([(y(x + step * e) - y(x - step * e)) / (2 * step) for e in np.eye(10)], axis=1)
        Jdy = np.stack([(dy(x + step * e) - dy(x - step * e)) / (2 * step) for e in np.eye(10)], axis=1)
        np.testing.assert_allclose(t.dy, Jy @ f, atol=1e-7)
        np.testing.assert_allclose(t.Lf2y, Jdy @ f, rtol=1e-6, atol=1e-5)
        np.testing.assert_allclose(t.LgLfy, Jdy @ g, rtol=1e-6, atol=1e-7)
        # Contact rows: Acu u <= bcu is [N >= delta_N, |F| <= k_f N] of the ground reaction.
        gr = walking.ground_reaction(r, ws, x)
        rows = walking.contact_rows(gr, walking.contact_limits(r))
        np.testing.assert_allclose(t.Acu, rows.A, atol=1e-12)
        np.testing.assert_allclose(t.bcu, rows.b, atol=1e-12)
        # A controller step on the C++ system equals the step on its terms.
        s = control.ControllerSettings()
        sys.apply_torque_bounds(s)
        np.testing.assert_allclose(s.u_max, [150.0] * 4, atol=0)
        a = control.Controller(dims, s).compute(sys, x)
        b = control.Controller(dims, s).compute(t)
        np.testing.assert_allclose(a.u, b.u, rtol=0, atol=1e-12)
        self.assertTrue(np.all(np.abs(a.u) <= 150.0 + 1e-9))
        # A reused data object (create_data) gives the same terms, bit for bit, after other states; the data of
        # another model is rejected.
        data = sys.create_data()
        out = control.AffineTerms(dims)
        sys.evaluate(data, x + 0.01, out)
        sys.evaluate(data, x, out)
        for name in ("y", "dy", "Lf2y", "LgLfy", "Acu", "bcu"):
            np.testing.assert_array_equal(getattr(out, name), getattr(t, name))
        c = control.Controller(dims, s).compute(sys, data, x)
        np.testing.assert_array_equal(c.u, a.u)
        other = walking.RabbitControlModel(r, make_gait(r))
        with self.assertRaises(ValueError):
            sys.evaluate(other.create_data(), x, out)

    def test_python_stance_barrier(self):
        r = walking.Rabbit.load(model.default_model_path())
        ws = walking.RabbitWorkspace(r)
        sys = walking.RabbitControlModel(r, make_gait(r))
        sys.add_barrier(FootHeight(0.05, 20.0))
        self.assertEqual(sys.dimensions().n_barriers, 1)
        self.assertEqual(sys.barrier_names(), ["foot_height"])
        x = np.array([0.1, -0.15, 0.35, 0.4, 0.05, -0.8, 1.1, 0.2, -0.5, 0.1])
        t = sys.terms(x)
        sf = walking.swing_foot(r, ws, x)
        self.assertAlmostEqual(t.h[0], 20.0 * (sf.p[1] + 0.05) + sf.v[1], places=12)
        # h' along the closed-loop flow x' = f + g u equals Lfh + Lgh u (central difference in time).
        u = np.array([20.0, -10.0, 5.0, 15.0])
        f, g = walking.stance_vector_fields(r, ws, x)
        xdot = f + g @ u
        step = 1e-6
        hdot = (sys.terms(x + step * xdot).h[0] - sys.terms(x - step * xdot).h[0]) / (2 * step)
        self.assertAlmostEqual(t.Lfh[0] + t.Lgh[0] @ u, hdot, delta=1e-5 * (1 + abs(hdot)))
        # The controller enforces the Python barrier's row h' >= -gamma h. With clearance -0.03 m the row is
        # violated at x (h < 0) and binding: the step differs from the barrier-free one and the margin is zero.
        low = walking.RabbitControlModel(r, make_gait(r))
        low.add_barrier(FootHeight(-0.03, 20.0))
        s = control.ControllerSettings()
        s.barriers = [control.BarrierSettings(control.BarrierKind.Exponential, 10.0)]
        low.apply_torque_bounds(s)
        res = control.Controller(low.dimensions(), s).compute(low, x)
        free = control.Controller(sys.dimensions(), s).compute(sys, x)  # clearance 0.05: row inactive at x
        tl = low.terms(x)
        self.assertLess(tl.h[0], 0.0)
        self.assertEqual(res.fallback, control.Fallback.None_)
        margin = tl.Lfh[0] + tl.Lgh[0] @ res.u + 10.0 * tl.h[0]
        self.assertAlmostEqual(res.barrier_margin[0], margin, delta=1e-9)
        self.assertLess(abs(margin), 1e-8)
        self.assertGreater(free.barrier_margin[0], 1.0)
        self.assertGreater(np.abs(res.u - free.u).max(), 1.0)
        self.assertAlmostEqual(res.barrier_h[0], tl.h[0], places=12)


if __name__ == "__main__":
    unittest.main()
