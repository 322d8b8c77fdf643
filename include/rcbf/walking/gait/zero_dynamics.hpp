#pragma once
// The hybrid zero dynamics of a gait (Westervelt et al. 2007, ch. 5-6) and its periodic orbit on the nominal
// model. On Z = {y = 0, y' = 0}: q = Phi(theta), and the unactuated row of D ddq + H = B u gives
//   theta'' = kappa1(theta) theta'^2 + kappa2(theta),
// so w = theta'^2 obeys the *linear* ODE  dw/dtheta = 2 kappa1 w + 2 kappa2  over one step. Its solution
// w(theta-) = Phi_h w+ + Phi_p (RK4 in theta), the impact w+ = delta^2 w- (impact map, linear in the velocity)
// give the restricted Poincare map  w- -> delta^2 Phi_h w- + Phi_p,  with fixed point
// w-* = Phi_p / (1 - delta^2 Phi_h)  and eigenvalue  delta^2 Phi_h  (exists and is stable iff 0 < eig < 1 and
// w > 0 along the step). Torques on Z are u = (D Phi' theta'' + D Phi'' w + H).head(4), affine in w.
#include "rcbf/walking/gait/virtual_constraints.hpp"

#include <string>
#include <vector>

namespace rcbf::walking {

struct ZeroDynamicsSettings {
  int steps = 400;     // RK4 steps in theta over one step (even); accuracy: see docs/gait.md
  int samples = 41;    // evenly spaced samples in s reported in Orbit::samples ((samples-1) divides steps)
  // Throws std::invalid_argument naming the field.
  void validate() const;
};

// One sample of the periodic orbit.
struct OrbitSample {
  double s = 0.0, theta = 0.0;
  double dtheta = 0.0;   // rad/s (sqrt of w; 0 if w < 0)
  double time = 0.0;     // s since the start of the step
  Vec5 q, dq;
  Vec4 u;                // N m
  Vec2 lambda;           // [F; N] at the stance foot (N)
  Vec2 swing_foot;       // swing foot relative to the stance foot (m)
};

// The coefficients at one phase angle: theta'' = kappa1 w + kappa2, u = u_w w + u_0 (N m), w = theta'^2.
struct ZeroDynamicsPoint {
  SurfacePoint p;
  double kappa1 = 0.0, kappa2 = 0.0;
  Vec4 u_w, u_0;
};
ZeroDynamicsPoint zeroDynamicsPoint(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait, double theta);

// The integrated zero dynamics of one step: w(theta_k) = phi_h[k] w+ + phi_p[k] on the grid
// theta_k = theta+ + k (theta- - theta+) / steps, and the impact factor delta = theta+' / theta-'.
struct ZeroDynamics {
  int steps = 0;
  double h = 0.0;                          // grid step in theta (rad)
  std::vector<ZeroDynamicsPoint> points;   // at the half-step grid, 2 steps + 1 points
  std::vector<double> phi_h, phi_p;        // steps + 1
  double delta = 0.0;
  ImpactResult unit_impact;                // impact of the end of Z with theta-' = 1
  // Restricted Poincare map w+ -> delta^2 (phi_h w+ + phi_p): eigenvalue and fixed point w+.
  double eigenvalue() const { return delta * delta * phi_h.back(); }
  double fixedPointWPlus() const { return delta * delta * phi_p.back() / (1.0 - eigenvalue()); }
  // Periodicity defect of a post-impact w+: delta^2 w(theta-) - w+ (rad^2/s^2).
  double periodicityDefect(double w_plus) const {
    return delta * delta * (phi_h.back() * w_plus + phi_p.back()) - w_plus;
  }
};
// Throws std::invalid_argument for bad settings or a singular zero dynamics (e5' D Phi' = 0).
ZeroDynamics integrateZeroDynamics(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait,
                                   const ZeroDynamicsSettings& settings = {});

struct Orbit {
  bool exists = false;       // 0 < eigenvalue < 1, w- > 0 and w > 0 along the whole step
  std::string reason;        // why not, when !exists
  double eigenvalue = 0.0;   // delta^2 Phi_h of the restricted Poincare map (w- -> w-)
  double delta = 0.0;        // theta+' / theta-' across the impact
  double w_minus = 0.0;      // fixed point theta-'^2 (rad^2/s^2); may be <= 0 when !exists
  double min_w = 0.0;        // min of w over the step on the fixed point (rad^2/s^2)
  double max_unactuated_residual = 0.0;  // max |row 5 of D ddq + H| on the samples: ~0 checks the ODE
  ImpactResult impact;       // the impact at the fixed point's pre-impact state
  std::vector<OrbitSample> samples;  // on the fixed point (w clamped at 0 when !exists)
  GaitProperties properties; // all fields (dtheta_plus etc.) of the fixed point
};

// The step that starts on Z with post-impact w+ = theta+'^2 (not necessarily periodic): samples and properties.
Orbit evaluateStep(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait, const ZeroDynamics& zd,
                   double w_plus, int samples);

// The periodic orbit of `gait` on `rabbit` (its hybrid invariance is assumed: use imposeHybridInvariance).
// Never throws for a gait that merely has no orbit: Orbit::exists and reason say so. Throws
// std::invalid_argument for bad settings or if the zero dynamics is singular (e5' D Phi' = 0 somewhere).
Orbit periodicOrbit(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait,
                    const ZeroDynamicsSettings& settings = {});

}  // namespace rcbf::walking
