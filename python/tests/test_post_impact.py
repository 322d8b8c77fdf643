"""rcbf.walking post-impact correction and the walk's hooks: start_gait_at on the committed gait (y = 0, y' = 0
at the post-impact state, checked with the bound output kinematics, RabbitControlModel and a numpy Bezier), and
one short robust walk whose on_control_step callback sees every control step (QPs re-solved in Python)."""
import math
import os
import unittest

import numpy as np

import rcbf.control as control
import rcbf.model as model
import rcbf.qp as qp
import rcbf.walking as walking

GAIT = "gaits/rabbit_0.45.yaml"


def bezier(alpha, s):
    """h_d(s) and dh_d/ds of Bezier coefficients alpha (4 x (M+1)), from the Bernstein basis."""
    M = alpha.shape[1] - 1
    b = np.array([math.comb(M, k) * s ** k * (1 - s) ** (M - k) for k in range(M + 1)])
    db = np.array([math.comb(M - 1, k) * s ** k * (1 - s) ** (M - 1 - k) for k in range(M)])
    return alpha @ b, M * (np.diff(alpha, axis=1) @ db)


def outputs_numpy(gait, x):
    """y = q_a - h_d(s), y' = dq_a - h_d'(s) s', with theta' by a central difference of phase_angle along dq."""
    q, dq = x[:5], x[5:]
    ph = gait.phase
    rng = ph.theta_minus - ph.theta_plus
    s = (walking.phase_angle(ph, q) - ph.theta_plus) / rng
    step = 1e-6
    dtheta = (walking.phase_angle(ph, q + step * dq) - walking.phase_angle(ph, q - step * dq)) / (2 * step)
    hd, dhd = bezier(gait.alpha, s)
    return q[:4] - hd, dq[:4] - dhd * dtheta / rng, s


def gait_present():
    return os.path.exists(walking.resolve_path(GAIT))


@unittest.skipUnless(gait_present(), "gait file not in the source tree")
class StartGaitAt(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.rabbit = walking.Rabbit.load(model.default_model_path())
        cls.ws = walking.RabbitWorkspace(cls.rabbit)
        cls.file = walking.load_gait(walking.resolve_path(GAIT))
        cls.gait = cls.file.gait

    def off_orbit_post_impact(self):
        # The end of the gait's step (on Z at theta-, at its pre-impact phase velocity), pushed off Z: a torso
        # and a stance knee error and a 15 % faster, skewed velocity; then the rigid impact.
        g = self.gait
        end = walking.surface_point(g, g.phase.theta_minus)
        x = np.concatenate([end.q, end.dq_dtheta * self.file.properties.dtheta_plus * 1.1])
        x[[0, 2, 4]] += [0.03, -0.02, 0.01]
        x[5:] *= [1.15, 0.9, 1.05, 1.2, 1.0]
        return walking.impact_map(self.rabbit, self.ws, x).x_plus

    def test_outputs_vanish_at_the_post_impact_state(self):
        g = self.gait
        x_plus = self.off_orbit_post_impact()
        before = walking.output_kinematics(g, x_plus[:5], x_plus[5:])
        self.assertGreater(np.abs(before.y).max(), 5e-3)  # the library gait does not start there
        self.assertGreater(np.abs(before.dy).max(), 5e-2)
        alpha0 = g.alpha.copy()
        ok, started = walking.start_gait_at(g, x_plus)
        self.assertTrue(ok)
        np.testing.assert_array_equal(g.alpha, alpha0)  # the argument is not modified
        after = walking.output_kinematics(started, x_plus[:5], x_plus[5:])
        self.assertLess(np.abs(after.y).max(), 1e-13)
        self.assertLess(np.abs(after.dy).max(), 1e-12)
        self.assertLess(abs(after.phase.s), 1e-14)
        # The same through the controllers' model and through a Bezier written here.
        terms = walking.RabbitControlModel(self.rabbit, started).terms(x_plus)
        self.assertLess(np.abs(terms.y).max(), 1e-13)
        self.assertLess(np.abs(terms.dy).max(), 1e-12)
        y, dy, s = outputs_numpy(started, x_plus)
        self.assertLess(abs(s), 1e-14)
        self.assertLess(np.abs(y).max(), 1e-13)
        self.assertLess(np.abs(dy).max(), 1e-7)  # the finite-difference theta'
        y0, dy0, _ = outputs_numpy(g, x_plus)
        np.testing.assert_allclose(y0, before.y, atol=1e-12)
        np.testing.assert_allclose(dy0, before.dy, atol=1e-7)
        # Only theta+, alpha_0 and alpha_1 change: the step still ends on the library gait.
        self.assertAlmostEqual(started.phase.theta_plus, walking.phase_angle(g.phase, x_plus[:5]), places=14)
        self.assertEqual(started.phase.theta_minus, g.phase.theta_minus)
        np.testing.assert_array_equal(started.alpha[:, 2:], g.alpha[:, 2:])
        np.testing.assert_allclose(started.alpha[:, 0], x_plus[:4], atol=0)
        end_a = walking.surface_point(started, g.phase.theta_minus).q
        end_b = walking.surface_point(g, g.phase.theta_minus).q
        np.testing.assert_allclose(end_a, end_b, atol=1e-14)

    def test_no_forward_step_leaves_the_gait(self):
        x_plus = self.off_orbit_post_impact()
        backwards = x_plus.copy()
        backwards[5:] *= -1.0  # theta'+ < 0
        ok, same = walking.start_gait_at(self.gait, backwards)
        self.assertFalse(ok)
        np.testing.assert_array_equal(same.alpha, self.gait.alpha)
        self.assertEqual(same.phase.theta_plus, self.gait.phase.theta_plus)
        end = walking.surface_point(self.gait, self.gait.phase.theta_minus)  # theta(q) = theta-: nothing left
        ok, _ = walking.start_gait_at(self.gait, np.concatenate([end.q, end.dq_dtheta]))
        self.assertFalse(ok)
        with self.assertRaises(TypeError):
            walking.start_gait_at(self.gait, np.zeros(9))


CONFIG = "config/experiment.yaml"


def config_files_present():
    if not os.path.exists(walking.resolve_path(CONFIG)):
        return False
    cfg = walking.load_experiment_config(walking.resolve_path(CONFIG))
    return all(os.path.exists(walking.resolve_path(p)) for p in cfg.gaits.files + [cfg.bounds])


def first_sample_of_each_step(tr, steps):
    return [int(np.argmax(tr["step"] == k)) for k in range(steps)]


@unittest.skipUnless(config_files_present(), "config, gait or bounds file not in the source tree")
class WalkHooks(unittest.TestCase):
    def test_on_control_step_and_step_gaits(self):
        cfg = walking.load_experiment_config(walking.resolve_path(CONFIG))  # the CLI's default config
        self.assertTrue(cfg.controller.post_impact_correction)
        walker = walking.Walker(cfg)

        # A raising callback stops the walk with its own exception; the Walker stays usable.
        def boom(view):
            raise KeyError("from the callback")

        with self.assertRaises(KeyError):
            walker.walk(walking.WalkOptions(walking.ControllerKind.Robust, load=15.0, seed=3, on_control_step=boom))
        with self.assertRaises(TypeError):
            walking.WalkOptions(on_control_step=3)

        calls, sizes, solved, kept = [], [], [], []

        def hook(view):
            r = view.result()
            if not calls:
                kept.append(view)
                self.assertEqual(view.settings.mode, control.Mode.Robust)
                self.assertEqual(view.dimensions.n_barriers, 3)
            if len(calls) % 97 == 0:
                p = view.last_problem()
                sizes.append((p.n, p.p, p.m))
                solved.append((r, qp.solve(p)))
            calls.append(r.u.copy())

        opts = walking.WalkOptions(walking.ControllerKind.Robust, load=15.0, seed=3, record=True,
                                   on_control_step=hook)
        self.assertIs(opts.on_control_step, hook)
        res = walker.walk(opts)
        self.assertIs(res.options.on_control_step, hook)
        self.assertEqual(len(calls), res.control_steps)
        self.assertGreater(res.control_steps, 100)
        tr = res.trajectory()
        # One recorded sample per control step with the same input, except the step at which the walk is seen to
        # be over (finished, or failed at an impact), which is not recorded.
        self.assertIn(len(calls) - len(tr["u"]), (0, 1))
        np.testing.assert_array_equal(np.array(calls[:len(tr["u"])]), tr["u"])
        # The view does not outlive its call.
        self.assertFalse(kept[0].valid)
        with self.assertRaises(RuntimeError):
            kept[0].last_problem()
        # One QP size all along (3 barrier rows, 3 contact rows, 4 torques); re-solving a step's main QP from
        # Python gives that step's mu (the first decision variables) when the controller solved it.
        self.assertGreaterEqual(len(sizes), 10)
        self.assertEqual(len(set(sizes)), 1, sizes)
        self.assertGreaterEqual(sizes[0][0], 4)
        checked = 0
        for r, sol in solved:
            if r.fallback == control.Fallback.None_:
                self.assertEqual(sol.status, qp.Status.Solved)
                np.testing.assert_allclose(sol.x[:4], r.mu, rtol=1e-6, atol=1e-6 * (1 + np.abs(r.mu).max()))
                checked += 1
        self.assertGreater(checked, len(solved) // 2)

        # One gait per step started: the first step and every landing inside its stone with a valid impact start
        # one, up to the number of stones.
        started = min(res.terrain.steps(), 1 + sum(l.inside and l.impact_valid for l in res.landings))
        self.assertGreaterEqual(started, 2)
        self.assertEqual(len(res.step_gaits), started)
        self.assertEqual(len(res.gait_per_step), started)
        # The robot starts on the first gait's surface, and the simulator samples at each impact, so the first
        # sample of step k is the post-impact state x+ where the corrected gait has y = 0, y' = 0.
        firsts = first_sample_of_each_step(tr, started)
        for k, i in enumerate(firsts):
            out = walking.output_kinematics(res.step_gaits[k], tr["x"][i, :5], tr["x"][i, 5:])
            self.assertLess(np.abs(out.y).max(), 1e-12, k)
            self.assertLess(np.abs(out.dy).max(), 1e-10, k)

        # Without the correction the step gaits are the library blends, which the impacts miss.
        cfg.controller.post_impact_correction = False
        plain = walking.Walker(cfg).walk(walking.WalkOptions(walking.ControllerKind.Robust, load=15.0, seed=3,
                                                             record=True))
        ptr = plain.trajectory()
        steps = min(len(plain.step_gaits), 4)
        self.assertGreaterEqual(steps, 2)
        errors = []
        for k, i in enumerate(first_sample_of_each_step(ptr, steps)):
            out = walking.output_kinematics(plain.step_gaits[k], ptr["x"][i, :5], ptr["x"][i, 5:])
            errors.append(max(np.abs(out.y).max(), np.abs(out.dy).max()))
        self.assertLess(errors[0], 1e-10)
        self.assertGreater(min(errors[1:]), 1e-3, errors)

    def test_callbacks_from_threads(self):
        # walk() releases the GIL and each callback takes it back: walks with callbacks on two Python threads
        # give the same runs as one after the other.
        import threading
        cfg = walking.load_experiment_config(walking.resolve_path(CONFIG))
        cfg.terrain.stones = 4
        out = {}

        def run(seed):
            n = [0]

            def hook(view):
                n[0] += 1

            r = walking.Walker(cfg).walk(walking.WalkOptions(walking.ControllerKind.Robust, 15.0, seed,
                                                             on_control_step=hook))
            out[seed] = (n[0], r.control_steps, r.sim_time)

        threads = [threading.Thread(target=run, args=(seed,)) for seed in (1, 2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for seed in (1, 2):
            alone = walking.Walker(cfg).walk(walking.WalkOptions(walking.ControllerKind.Robust, 15.0, seed))
            self.assertEqual(out[seed], (alone.control_steps, alone.control_steps, alone.sim_time))


if __name__ == "__main__":
    unittest.main()
