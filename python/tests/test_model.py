"""rcbf.model and rcbf.walking.Rabbit from Python, checked against closed forms, finite differences of the
energies, a second tree (the extended 7-DOF model) and conservation laws."""
import os
import unittest

import numpy as np

import rcbf.model as model
import rcbf.walking as walking

import rcbf

SOURCE = os.path.join(os.path.dirname(__file__), "..", "..")
RABBIT_YAML = os.path.join(SOURCE, "models", "rabbit.yaml")

# A fixed stance state (rad, rad/s): stance leg behind the hip, swing leg in front, knees bent the human way.
Q0 = np.array([0.25, -0.35, 0.2, 0.45, 0.08])
DQ0 = np.array([-0.9, 1.4, 0.3, -0.6, 0.2])


def fd_jacobian(fun, x, step=1e-6):
    x = np.asarray(x, float)
    cols = []
    for i in range(x.size):
        e = np.zeros_like(x)
        e[i] = step
        cols.append((np.asarray(fun(x + e)) - np.asarray(fun(x - e))) / (2 * step))
    return np.stack(cols, axis=-1)


class DataRoot(unittest.TestCase):
    def test_the_module_finds_the_checkout_it_was_built_in(self):
        # CTest sets no RCBF_DATA_DIR: the module found the checkout above its own file (build/python).
        if os.environ.get("RCBF_DATA_DIR"):
            self.skipTest("RCBF_DATA_DIR is set")
        self.assertEqual(os.path.realpath(rcbf.data_root()), os.path.realpath(SOURCE))
        self.assertEqual(os.path.realpath(walking.resolve_path("config/experiment.yaml")),
                         os.path.realpath(os.path.join(SOURCE, "config", "experiment.yaml")))

    def test_a_missing_data_file_names_the_path_and_the_data_folder(self):
        with self.assertRaises(ValueError) as ctx:
            walking.resolve_path("gaits/does_not_exist.yaml")
        msg = str(ctx.exception)
        self.assertTrue(msg.startswith("gaits/does_not_exist.yaml: no such file"), msg)
        self.assertIn(rcbf.data_root(), msg)


class ModelFile(unittest.TestCase):
    def test_rabbit_file(self):
        d = model.load_model(RABBIT_YAML)
        self.assertEqual(d.name, "rabbit")
        self.assertEqual((d.torso.mass, d.femur.mass, d.tibia.mass), (12.0, 6.8, 3.2))
        self.assertAlmostEqual(d.total_mass(), 32.0, places=12)
        self.assertAlmostEqual(d.actuators.reflected_inertia(), 50 ** 2 * 3.32e-4, places=14)
        self.assertEqual(os.path.realpath(model.default_model_path()), os.path.realpath(RABBIT_YAML))

    def test_bad_file_names_the_key(self):
        with open(RABBIT_YAML) as f:
            text = f.read().replace("mass: 6.8", "mass: -6.8")
        with self.assertRaises(ValueError) as ctx:
            model.parse_model(text, "bad.yaml")
        self.assertIn("links.femur.mass", str(ctx.exception))
        with self.assertRaises(ValueError):
            model.load_model(os.path.join(SOURCE, "models", "does_not_exist.yaml"))

    def test_loaded_torso_parallel_axis(self):
        d = model.load_model(RABBIT_YAML)
        t = model.loaded_torso(d, model.Options(load_mass=10.0, load_position=0.5))
        c = (12.0 * 0.24 + 10.0 * 0.5) / 22.0
        self.assertAlmostEqual(t.mass, 22.0, places=12)
        self.assertAlmostEqual(t.com, c, places=12)
        self.assertAlmostEqual(t.inertia, 1.33 + 12.0 * (0.24 - c) ** 2 + 10.0 * (0.5 - c) ** 2, places=12)
        with self.assertRaises(ValueError):
            model.validate(d, model.Options(load_mass=-1.0))


class DoublePendulum(unittest.TestCase):
    """A fixed-base two-link pendulum built from Python, against its textbook mass matrix and energy."""
    m1, m2, l1, c1, c2, I1, I2, g = 2.0, 1.5, 0.7, 0.3, 0.4, 0.05, 0.03, 9.81

    def setUp(self):
        self.p = model.Planar(model.Base.Fixed, np.array([0.0, -self.g]))
        self.p.add_link(model.Link("upper", -1, mass=self.m1, com=np.array([0.0, -self.c1]), inertia=self.I1))
        self.p.add_link(model.Link("lower", 0, joint=np.array([0.0, -self.l1]), mass=self.m2,
                                   com=np.array([0.0, -self.c2]), inertia=self.I2))
        self.p.add_point("tip", 1, np.array([0.0, -0.8]))
        self.ws = model.Workspace(self.p)

    def test_mass_matrix_closed_form(self):
        m1, m2, l1, c1, c2, I1, I2 = self.m1, self.m2, self.l1, self.c1, self.c2, self.I1, self.I2
        for q in [np.array([0.3, -1.1]), np.array([-2.0, 0.4]), np.array([1.0, 2.5])]:
            c = np.cos(q[1])
            M = np.array([[I1 + I2 + m1 * c1 ** 2 + m2 * (l1 ** 2 + c2 ** 2 + 2 * l1 * c2 * c),
                           I2 + m2 * (c2 ** 2 + l1 * c2 * c)],
                          [I2 + m2 * (c2 ** 2 + l1 * c2 * c), I2 + m2 * c2 ** 2]])
            np.testing.assert_allclose(model.mass_matrix(self.p, self.ws, q), M, rtol=0, atol=1e-14)
            V = -self.g * (m1 * c1 * np.cos(q[0]) + m2 * (l1 * np.cos(q[0]) + c2 * np.cos(q[0] + q[1])))
            self.assertAlmostEqual(model.potential_energy(self.p, self.ws, q), V, places=13)
            # At rest the bias force is the gravity torque dV/dq.
            G = fd_jacobian(lambda qq: model.potential_energy(self.p, self.ws, qq), q)
            np.testing.assert_allclose(model.bias_forces(self.p, self.ws, q, np.zeros(2)), G, atol=1e-8)

    def test_tip_kinematics(self):
        q, v = np.array([0.4, 0.7]), np.array([1.3, -0.5])
        tip = model.point_position(self.p, self.ws, q, "tip")
        # phi > 0 swings a downward link backwards (-x): R(phi) (0, -r) = (-r sin phi, -r cos phi).
        expected = np.array([-self.l1 * np.sin(q[0]) - 0.8 * np.sin(q.sum()),
                             -self.l1 * np.cos(q[0]) - 0.8 * np.cos(q.sum())])
        np.testing.assert_allclose(tip, expected, atol=1e-15)
        J = model.point_jacobian(self.p, self.ws, q, "tip")
        np.testing.assert_allclose(J, fd_jacobian(lambda qq: model.point_position(self.p, self.ws, qq, 0), q),
                                   atol=1e-9)
        np.testing.assert_allclose(model.point_velocity(self.p, self.ws, q, v, "tip"), J @ v, atol=1e-14)

    def test_rnea_inverts_forward_dynamics(self):
        q, v, tau = np.array([0.2, -0.9]), np.array([0.5, 2.0]), np.array([1.0, -0.3])
        M = model.mass_matrix(self.p, self.ws, q)
        a = np.linalg.solve(M, tau - model.bias_forces(self.p, self.ws, q, v))
        np.testing.assert_allclose(model.rnea(self.p, self.ws, q, v, a), tau, atol=1e-13)

    def test_wrong_length_is_value_error(self):
        with self.assertRaises(ValueError):
            model.mass_matrix(self.p, self.ws, np.zeros(3))
        with self.assertRaises(ValueError):
            model.point_position(self.p, self.ws, np.zeros(2), "nope")


class RabbitDynamics(unittest.TestCase):
    def setUp(self):
        self.r = walking.Rabbit.load(RABBIT_YAML)
        self.ws = walking.RabbitWorkspace(self.r)

    def D(self, q):
        return walking.pinned_dynamics(self.r, self.ws, q, np.zeros(5))[0]

    def test_mass_matrix_symmetric_positive_definite(self):
        D, _ = walking.pinned_dynamics(self.r, self.ws, Q0, DQ0)
        self.assertEqual(D.shape, (5, 5))
        np.testing.assert_allclose(D, D.T, atol=1e-14)
        self.assertGreater(np.linalg.eigvalsh(D).min(), 1e-3)
        self.assertAlmostEqual(self.r.total_mass(), 32.0, places=12)

    def test_mass_matrix_equals_extended_model_restricted_to_stance(self):
        # D = T' De T with T = d qe / d q (stance foot held at the origin): the pinned tree against the
        # floating-base tree, whose kinetic energy is also summed link by link.
        qe = walking.extended_coordinates(self.r, self.ws, Q0)
        T = fd_jacobian(lambda q: walking.extended_coordinates(self.r, self.ws, q), Q0)
        dqe = walking.extended_velocity(self.r, self.ws, Q0, DQ0)
        np.testing.assert_allclose(dqe, T @ DQ0, atol=1e-8)
        De, _ = walking.extended_dynamics(self.r, self.ws, qe, dqe)
        D, _ = walking.pinned_dynamics(self.r, self.ws, Q0, DQ0)
        np.testing.assert_allclose(T.T @ De @ T, D, atol=1e-7)
        fl = self.r.floating
        fws = model.Workspace(fl)
        ke_links = model.kinetic_energy(fl, fws, walking.to_floating_order(qe), walking.to_floating_order(dqe))
        self.assertAlmostEqual(ke_links, 0.5 * DQ0 @ D @ DQ0, places=10)
        self.assertAlmostEqual(walking.kinetic_energy(self.r, self.ws, np.concatenate([Q0, DQ0])), ke_links,
                               places=10)

    def test_bias_is_lagrangian_derivative(self):
        # H = C dq + G from Lagrange's equations with dD/dq and dV/dq by central differences.
        _, H = walking.pinned_dynamics(self.r, self.ws, Q0, DQ0)
        dD = fd_jacobian(self.D, Q0)  # dD[i, j, k] = d D_ij / d q_k
        G = fd_jacobian(lambda q: walking.potential_energy(self.r, self.ws, q), Q0)
        coriolis = np.einsum("ijk,k,j->i", dD, DQ0, DQ0) - 0.5 * np.einsum("jki,j,k->i", dD, DQ0, DQ0)
        np.testing.assert_allclose(H, coriolis + G, atol=1e-6)

    def test_rotor_inertia_adds_reflected_inertia_on_actuated_joints(self):
        rot = walking.Rabbit.load(RABBIT_YAML, model.Options(rotor_inertia=True))
        D_rot = walking.pinned_dynamics(rot, walking.RabbitWorkspace(rot), Q0, DQ0)[0]
        np.testing.assert_allclose(D_rot - self.D(Q0), np.diag([50 ** 2 * 3.32e-4] * 4 + [0.0]), atol=1e-12)

    def test_load_increases_mass(self):
        heavy = walking.Rabbit.load(RABBIT_YAML, model.Options(load_mass=15.0))
        self.assertAlmostEqual(heavy.total_mass(), 47.0, places=12)
        self.assertEqual(heavy.options.load_mass, 15.0)

    def test_passive_flow_conserves_energy(self):
        # u = 0: RK4 on x' = f(x) from stance_vector_fields; the total energy stays put.
        x = np.concatenate([Q0, DQ0])
        f = lambda xx: walking.stance_vector_fields(self.r, self.ws, xx)[0]
        E0 = walking.total_energy(self.r, self.ws, x)
        dt = 1e-3
        for _ in range(200):
            k1 = f(x)
            k2 = f(x + 0.5 * dt * k1)
            k3 = f(x + 0.5 * dt * k2)
            k4 = f(x + dt * k3)
            x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        self.assertLess(abs(walking.total_energy(self.r, self.ws, x) - E0), 1e-7 * abs(E0))

    def test_vector_fields_match_acceleration(self):
        x = np.concatenate([Q0, DQ0])
        u = np.array([10.0, -20.0, 5.0, 30.0])
        f, g = walking.stance_vector_fields(self.r, self.ws, x)
        D, H = walking.pinned_dynamics(self.r, self.ws, Q0, DQ0)
        B = walking.input_matrix()
        np.testing.assert_allclose(B, np.vstack([np.eye(4), np.zeros((1, 4))]), atol=0)
        ddq = np.linalg.solve(D, B @ u - H)
        np.testing.assert_allclose(walking.acceleration(self.r, self.ws, x, u), ddq, atol=1e-10)
        np.testing.assert_allclose((f + g @ u)[5:], ddq, atol=1e-10)
        np.testing.assert_allclose((f + g @ u)[:5], DQ0, atol=0)

    def test_ground_reaction_from_extended_model(self):
        # [De, -E'; E, 0] [ddqe; lambda] = [Be u - He; -E' dqe]: lambda = A u + b, and ddq = pinned ddq.
        x = np.concatenate([Q0, DQ0])
        u = np.array([10.0, -20.0, 5.0, 30.0])
        qe = walking.extended_coordinates(self.r, self.ws, Q0)
        dqe = walking.extended_velocity(self.r, self.ws, Q0, DQ0)
        De, He = walking.extended_dynamics(self.r, self.ws, qe, dqe)
        E = walking.extended_foot_jacobian(self.r, self.ws, qe, False)
        Edq = walking.extended_foot_jdot_qdot(self.r, self.ws, qe, dqe, False)
        K = np.block([[De, -E.T], [E, np.zeros((2, 2))]])
        sol = np.linalg.solve(K, np.concatenate([walking.extended_input_matrix() @ u - He, -Edq]))
        lam = walking.ground_reaction_force(self.r, self.ws, x, u)
        np.testing.assert_allclose(lam, sol[7:], rtol=1e-9, atol=1e-9)
        gr = walking.ground_reaction(self.r, self.ws, x)
        np.testing.assert_allclose(gr.A @ u + gr.b, lam, atol=1e-9)
        np.testing.assert_allclose(gr(u), lam, atol=1e-12)
        np.testing.assert_allclose(sol[:5], walking.acceleration(self.r, self.ws, x, u), atol=1e-8)
        # Standing still upright with the legs straight and u = 0, N is the weight and F is zero.
        still = walking.ground_reaction_force(self.r, self.ws, np.zeros(10), np.zeros(4))
        np.testing.assert_allclose(still, [0.0, 32.0 * 9.81], atol=1e-9)

    def test_impact_map(self):
        # Symmetric straight legs: the swing foot is on the ground 2 l sin(a) ahead; hip moving forward and down.
        a = 0.22
        q = np.array([a, -a, 0.0, 0.0, 0.0])
        dq = np.array([-1.0, 1.5, 0.0, -0.4, 0.1])
        x = np.concatenate([q, dq])
        self.assertAlmostEqual(walking.swing_foot_height(self.r, self.ws, q), 0.0, places=14)
        imp = walking.impact_map(self.r, self.ws, x)
        self.assertAlmostEqual(imp.step_length, 2 * 0.8 * np.sin(a), places=12)
        qe = walking.extended_coordinates(self.r, self.ws, q)
        dqe = walking.extended_velocity(self.r, self.ws, q, dq)
        De, _ = walking.extended_dynamics(self.r, self.ws, qe, dqe)
        E = walking.extended_foot_jacobian(self.r, self.ws, qe, True)
        K = np.block([[De, -E.T], [E, np.zeros((2, 2))]])
        sol = np.linalg.solve(K, np.concatenate([De @ dqe, np.zeros(2)]))
        np.testing.assert_allclose(imp.dqe_plus, sol[:7], atol=1e-10)
        np.testing.assert_allclose(imp.impulse, sol[7:], atol=1e-10)
        np.testing.assert_allclose(E @ imp.dqe_plus, 0.0, atol=1e-12)  # the new stance foot sticks
        # The impulse acts at the impact point: angular momentum about it is conserved.
        fl = self.r.floating
        fws = model.Workspace(fl)
        p_imp = walking.extended_foot_position(self.r, self.ws, qe, True)
        qf = walking.to_floating_order(qe)
        L_minus = model.angular_momentum(fl, fws, qf, walking.to_floating_order(dqe), p_imp)
        L_plus = model.angular_momentum(fl, fws, qf, walking.to_floating_order(imp.dqe_plus), p_imp)
        self.assertAlmostEqual(L_plus, L_minus, places=10)
        np.testing.assert_allclose(imp.x_plus[:5], walking.relabel(q), atol=0)
        np.testing.assert_allclose(imp.x_plus[5:], walking.relabel_matrix() @ imp.dqe_plus[:5], atol=1e-14)
        self.assertEqual(imp.valid, imp.friction_ok and imp.liftoff_ok)
        self.assertEqual(imp.friction_ok, bool(imp.impulse[1] >= 0 and abs(imp.impulse[0]) <= 0.8 * imp.impulse[1]))

    def test_forward_rotation_gives_valid_impact(self):
        # Rigid straight legs pitching forward about the stance foot land with a compressive impulse inside the
        # friction cone, and the old stance foot lifts off.
        a = 0.22
        x = np.array([a, -a, 0.0, 0.0, 0.0, -0.5, 0.5, 0.0, 0.0, 1.2])
        self.assertLess(walking.swing_foot(self.r, self.ws, x).v[1], 0.0)
        imp = walking.impact_map(self.r, self.ws, x)
        self.assertTrue(imp.valid, imp.reason)
        self.assertGreater(imp.impulse[1], 0.0)
        self.assertGreaterEqual(imp.liftoff_velocity, 0.0)
        self.assertEqual(imp.reason, "")

    def test_bad_sizes_raise(self):
        with self.assertRaises(TypeError):
            walking.pinned_dynamics(self.r, self.ws, np.zeros(4), np.zeros(5))


if __name__ == "__main__":
    unittest.main()
