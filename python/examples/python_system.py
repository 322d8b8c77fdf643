"""A control-affine system written in Python, driven by rcbf's C++ CBF-CLF-QP controller.

A unit point mass on a line, q'' = u, tracks q_ref = 1 while a barrier keeps q <= 0.8 (eq. 20 with gamma_b).
Run:  PYTHONPATH=build/python /usr/bin/python3 python/examples/python_system.py
"""
import numpy as np

import rcbf.control as control


class PointMass(control.AffineSystem):
    q_ref, q_max, gamma_b = 1.0, 0.8, 5.0

    def __init__(self):
        super().__init__()  # required: the C++ base must be initialised

    def dimensions(self):
        return control.Dimensions(n_state=2, n_outputs=1, n_barriers=1)

    def evaluate(self, x, out):
        q, dq = x
        out.y[0] = q - self.q_ref  # y = q - q_ref, y'' = u: Lf2y = 0, LgLfy = 1
        out.dy[0] = dq
        out.Lf2y[0] = 0.0
        out.LgLfy[0, 0] = 1.0
        pb = control.position_barrier(self.gamma_b, self.q_max - q, -dq, 0.0)  # g = q_max - q, g'' = -u
        out.h[0], out.Lfh[0], out.Lgh[0, 0] = pb.h, pb.Lfh, -1.0


def main():
    system = PointMass()
    settings = control.ControllerSettings()
    settings.eps = 0.3
    settings.barriers = [control.BarrierSettings(control.BarrierKind.Exponential, gamma=5.0)]
    settings.u_min, settings.u_max = np.array([-20.0]), np.array([20.0])
    ctrl = control.Controller(system.dimensions(), settings)
    x, dt = np.array([0.0, 0.0]), 1e-3
    for k in range(3001):
        res = ctrl.compute(system, x)
        if k % 500 == 0:
            print(f"t={k * dt:4.1f} s  q={x[0]:+.4f}  dq={x[1]:+.4f}  u={res.u[0]:+8.3f}  "
                  f"h={res.barrier_h[0]:+.4f}  V={res.V:.3e}")
        x = x + dt * np.array([x[1], res.u[0]])  # explicit Euler is enough for a demo
    print(f"final q = {x[0]:.4f} (barrier q_max = {PointMass.q_max}, reference {PointMass.q_ref})")


if __name__ == "__main__":
    main()
