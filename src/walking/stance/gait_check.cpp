#include "rcbf/walking/stance/gait_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rcbf::walking {
namespace {

double relDiff(double a, double b) { return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-12}); }

}  // namespace

GaitCheck checkGait(const Rabbit& rabbit, const GaitFile& file, const GaitCheckSettings& st) {
  validateGait(file.gait);
  RabbitWorkspace ws(rabbit);
  GaitCheck c;
  const ZeroDynamicsSettings zs{st.steps, st.samples};
  c.orbit = periodicOrbit(rabbit, ws, file.gait, zs);
  const Orbit fine = periodicOrbit(rabbit, ws, file.gait, {2 * st.steps, st.samples});
  c.integration_error = std::max({relDiff(c.orbit.w_minus, fine.w_minus),
                                  relDiff(c.orbit.properties.step_duration, fine.properties.step_duration),
                                  relDiff(c.orbit.properties.torque_cost, fine.properties.torque_cost)});
  const GaitProperties &a = c.orbit.properties, &r = file.properties;
  const std::pair<const char*, std::pair<double, double>> props[] = {
      {"dtheta_plus", {a.dtheta_plus, r.dtheta_plus}},
      {"step_length", {a.step_length, r.step_length}},
      {"step_duration", {a.step_duration, r.step_duration}},
      {"speed", {a.speed, r.speed}},
      {"max_abs_torque", {a.max_abs_torque, r.max_abs_torque}},
      {"min_normal_force_mg", {a.min_normal_force, r.min_normal_force}},
      {"max_friction_ratio", {a.max_friction_ratio, r.max_friction_ratio}},
      {"swing_clearance_mid", {a.min_clearance_mid, r.min_clearance_mid}},
      {"cost_of_transport", {a.cost_of_transport, r.cost_of_transport}},
      {"torque_cost", {a.torque_cost, r.torque_cost}},
      {"zero_dynamics_eigenvalue", {a.zero_dynamics_eigenvalue, r.zero_dynamics_eigenvalue}},
      {"impact_friction_ratio", {a.impact_friction_ratio, r.impact_friction_ratio}},
      {"liftoff_velocity", {a.liftoff_velocity, r.liftoff_velocity}},
  };
  for (const auto& [name, v] : props) {
    const double d = relDiff(v.first, v.second);
    if (d >= c.max_recorded_difference) {
      c.max_recorded_difference = d;
      c.worst_recorded = name;
    }
  }
  c.hybrid_invariance_residual = hybridInvarianceResidual(rabbit, ws, file.gait);
  c.min_swing_clearance = 1e300;
  for (const OrbitSample& s : c.orbit.samples)
    if (s.s >= st.clearance_window - 1e-12 && s.s <= 1.0 - st.clearance_window + 1e-12)
      c.min_swing_clearance = std::min(c.min_swing_clearance, s.swing_foot(1));
  c.ok = c.orbit.exists;
  if (st.tracking && c.orbit.exists) {
    const Vec10 x_plus = c.orbit.impact.x_plus;
    c.tracking = trackingFixedPoint(rabbit, file.gait, st.tracking_settings, x_plus);
    c.tracking_eps = st.tracking_settings.controller.eps;
    c.tracking_p = st.tracking_settings.controller.p;
    c.tracking_period = st.tracking_settings.simulation.control_period;
    c.ok = c.ok && c.tracking->converged;
  }
  return c;
}

nlohmann::json toJson(const GaitCheck& c) {
  const GaitProperties& p = c.orbit.properties;
  nlohmann::json j;
  j["orbit_exists"] = c.orbit.exists;
  if (!c.orbit.exists) j["orbit_reason"] = c.orbit.reason;
  j["step_length_m"] = p.step_length;
  j["step_duration_s"] = p.step_duration;
  j["speed_m_per_s"] = p.speed;
  j["max_abs_torque_Nm"] = p.max_abs_torque;
  j["min_normal_force_mg"] = p.min_normal_force;
  j["max_friction_ratio"] = p.max_friction_ratio;
  j["swing_clearance_mid_m"] = p.min_clearance_mid;
  j["min_swing_clearance_m"] = c.min_swing_clearance;
  j["cost_of_transport"] = p.cost_of_transport;
  j["torque_cost_N2ms"] = p.torque_cost;
  j["dtheta_plus_rad_per_s"] = p.dtheta_plus;
  j["zero_dynamics_eigenvalue"] = p.zero_dynamics_eigenvalue;
  j["impact_friction_ratio"] = p.impact_friction_ratio;
  j["liftoff_velocity_m_per_s"] = p.liftoff_velocity;
  j["hybrid_invariance_residual"] = c.hybrid_invariance_residual;
  j["integration_error"] = c.integration_error;
  j["max_recorded_difference"] = c.max_recorded_difference;
  j["worst_recorded_property"] = c.worst_recorded;
  if (c.tracking) {
    const TrackingFixedPoint& t = *c.tracking;
    nlohmann::json k;
    k["converged"] = t.converged;
    k["clf_eps"] = c.tracking_eps;
    k["clf_p"] = c.tracking_p;
    k["control_period_s"] = c.tracking_period;
    k["stable"] = !t.eigenvalue_moduli.empty() && t.eigenvalue_moduli.front() < 1.0;
    if (!t.message.empty()) k["message"] = t.message;
    k["newton_iterations"] = t.iterations;
    k["residual"] = t.residual;
    k["distance_to_zero_dynamics_orbit"] = t.distance_to_guess;
    k["eigenvalue_moduli"] = t.eigenvalue_moduli;
    k["max_eigenvalue_modulus"] = t.eigenvalue_moduli.empty() ? 0.0 : t.eigenvalue_moduli.front();
    k["step_duration_s"] = t.step.duration;
    k["max_abs_torque_Nm"] = t.step.max_abs_torque;
    k["min_normal_force_mg"] = t.step.min_normal_force;
    k["max_friction_ratio"] = t.step.max_friction_ratio;
    k["max_output_error_rad"] = t.step.max_output_error;
    k["x_star"] = std::vector<double>(t.x_star.data(), t.x_star.data() + kNx);
    j["tracking_fixed_point"] = k;
  }
  j["ok"] = c.ok;
  return j;
}

std::string summary(const GaitCheck& c) {
  const GaitProperties& p = c.orbit.properties;
  std::ostringstream s;
  s << "zero dynamics orbit: " << (c.orbit.exists ? "exists" : "none (" + c.orbit.reason + ")") << "\n"
    << "  step length " << p.step_length << " m, duration " << p.step_duration << " s, speed " << p.speed
    << " m/s\n  max |u| " << p.max_abs_torque << " N m, min N " << p.min_normal_force << " m g, max |F/N| "
    << p.max_friction_ratio << ", swing clearance " << p.min_clearance_mid << " m (mid), " << c.min_swing_clearance
    << " m (min)\n  cost of transport " << p.cost_of_transport << ", eigenvalue " << p.zero_dynamics_eigenvalue
    << ", recorded properties agree to " << c.max_recorded_difference << " (" << c.worst_recorded << ")\n";
  if (c.tracking) {
    const TrackingFixedPoint& t = *c.tracking;
    s << "CLF-QP (eps " << c.tracking_eps << ", p " << c.tracking_p << ") Poincare map: "
      << (t.converged ? "fixed point" : "NOT converged: " + t.message) << ", residual "
      << t.residual << ", |eig| =";
    for (double m : t.eigenvalue_moduli) s << " " << m;
    s << "\n";
  }
  return s.str();
}

}  // namespace rcbf::walking
