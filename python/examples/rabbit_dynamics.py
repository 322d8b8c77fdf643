"""RABBIT from Python: stance dynamics, ground reaction and an impact at a symmetric double-support pose.

Run:  PYTHONPATH=build/python /usr/bin/python3 python/examples/rabbit_dynamics.py [LOAD_KG]
"""
import sys

import numpy as np

import rcbf.model as model
import rcbf.walking as walking


def main():
    load = float(sys.argv[1]) if len(sys.argv) > 1 else 0.0
    rabbit = walking.Rabbit.load(model.default_model_path(), model.Options(load_mass=load))
    ws = walking.RabbitWorkspace(rabbit)
    a = 0.22  # rad: straight legs, stance foot behind the hip, swing foot on the ground in front
    q = np.array([a, -a, 0.0, 0.0, 0.0])
    dq = np.array([-0.5, 0.5, 0.0, 0.0, 1.2])  # the whole robot pitching forward about the stance foot
    x = np.concatenate([q, dq])
    D, H = walking.pinned_dynamics(rabbit, ws, q, dq)
    print(f"total mass {rabbit.total_mass():.1f} kg; eig(D) = {np.round(np.linalg.eigvalsh(D), 4)}")
    print(f"H = {np.round(H, 3)}")
    u = np.zeros(4)
    F, N = walking.ground_reaction_force(rabbit, ws, x, u)
    print(f"ground reaction at u = 0: F = {F:.2f} N, N = {N:.2f} N (m g = {rabbit.total_mass() * 9.81:.2f} N)")
    imp = walking.impact_map(rabbit, ws, x)
    print(f"impact: step {imp.step_length:.3f} m, impulse [F, N] = {np.round(imp.impulse, 3)} N s, "
          f"valid = {imp.valid} {imp.reason}")
    print(f"x+ = {np.round(imp.x_plus, 3)}")


if __name__ == "__main__":
    main()
