"""URDF bipeds from Python: rcbf.model.load_model reads models/rabbit.urdf as models/rabbit.yaml (same mass
matrix and bias forces), model_from_urdf / read_urdf give the description and the joint map, write_urdf and
write_model round-trip, and a bad URDF is a ValueError naming the joint."""
import os
import unittest

import numpy as np

import rcbf.model as model

SOURCE = os.path.join(os.path.dirname(__file__), "..", "..")
MODELS = os.path.join(SOURCE, "models")


def fields(d):
    return [d.name, d.gravity, d.actuators.gear_ratio, d.actuators.rotor_inertia] + [
        getattr(getattr(d, link), f) for link in ("torso", "femur", "tibia") for f in ("mass", "length", "inertia", "com")]


class Urdf(unittest.TestCase):
    def test_rabbit_urdf_is_the_yaml_model(self):
        yaml = model.load_model(os.path.join(MODELS, "rabbit.yaml"))
        urdf = model.load_model(os.path.join(MODELS, "rabbit.urdf"))
        self.assertEqual(fields(urdf), fields(yaml))
        self.assertEqual(fields(model.model_from_urdf(os.path.join(MODELS, "rabbit.urdf"))), fields(yaml))
        rng = np.random.default_rng(5)
        for rotor in (False, True):
            o = model.Options(rotor_inertia=rotor)
            a, b = model.make_biped(urdf, o), model.make_biped(yaml, o)
            wa, wb = model.Workspace(a), model.Workspace(b)
            for _ in range(20):
                q, v = rng.uniform(-3, 3, 7), rng.uniform(-4, 4, 7)
                np.testing.assert_array_equal(model.mass_matrix(a, wa, q), model.mass_matrix(b, wb, q))
                np.testing.assert_array_equal(model.bias_forces(a, wa, q, v), model.bias_forces(b, wb, q, v))

    def test_joint_map_and_round_trip(self):
        u = model.read_urdf(os.path.join(MODELS, "compact.urdf"))
        self.assertEqual([j.name for j in u.joints], ["hip_a", "hip_b", "knee_a", "knee_b"])
        self.assertEqual([j.sign for j in u.joints], [1.0, 1.0, -1.0, -1.0])
        self.assertEqual((u.joints[2].lower, u.joints[2].upper), (-0.05, 2.5))
        self.assertIsNone(u.joints[0].lower)
        d = u.description
        self.assertAlmostEqual(d.total_mass(), 34.8, places=12)
        self.assertEqual(fields(model.parse_urdf(model.write_urdf(d)).description), fields(d))
        self.assertEqual(fields(model.parse_model(model.write_model(d))), fields(d))

    def test_bad_urdf_is_a_value_error(self):
        text = model.write_urdf(model.load_model(os.path.join(MODELS, "rabbit.yaml")))
        bad = text.replace('<axis xyz="0 1 0"/>', '<axis xyz="1 0 0"/>', 1)
        with self.assertRaisesRegex(ValueError, r"^bad.urdf: joint hip_1: axis 1 0 0"):
            model.parse_urdf(bad, "bad.urdf")


if __name__ == "__main__":
    unittest.main()
