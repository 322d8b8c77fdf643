#pragma once
// The Poincare map of RABBIT walking under the CLF-QP tracking controller (paper eq. 13 with the contact rows
// of eq. 12 and the torque bounds of Remark 2) on the nominal model, with the section just after impact:
//   P(x+) = the post-impact state of the next impact, simulated by hybrid::Simulator (zero-order hold).
// Its fixed point is found by Newton on the full state (10) with a central-difference Jacobian; the moduli of
// the eigenvalues of DP at the fixed point measure orbital stability (one is ~0: the section's normal).
#include "rcbf/control/controller.hpp"
#include "rcbf/hybrid/simulator.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"

#include <string>
#include <vector>

namespace rcbf::walking {

// The default CLF slack weight of gait tracking is p = 1e4: with the control layer's generic p = 1e2 the relaxed
// CLF row is cheap to violate and the tracking orbit of gaits/rabbit_0.45.yaml is unstable (largest eigenvalue
// moduli 2.75 and 1.005); at p = 1e4 the largest is 0.616, the zero dynamics' own (docs/gait.md).
inline control::ControllerSettings defaultTrackingController() {
  control::ControllerSettings c;
  c.p = 1e4;
  return c;
}

struct TrackingSettings {
  control::ControllerSettings controller = defaultTrackingController();  // Mode::Nominal, eps = 0.1, p = 1e4
  RabbitControlSettings model;             // contact rows 0.1 m g / 0.8, |u| <= 150 N m
  hybrid::SimulationSettings simulation;   // control period 1 ms; t_final and max_events are set per step
  double max_step_time = 3.0;              // s, a step that takes longer is a failure
  double fd_step = 1e-6;                   // central-difference step on the state (rad, rad/s)
  int max_iterations = 10;                 // Newton iterations
  double tolerance = 1e-8;                 // max |P(x) - x| accepted
};

// One step of the closed loop from the post-impact state x0.
struct TrackingStep {
  bool ok = false;
  std::string message;  // why not ok (fall, invalid impact, timeout)
  Vec10 x_next;         // post-impact state of the next impact
  double duration = 0.0;
  double max_abs_torque = 0.0;       // N m, over the control samples
  double min_normal_force = 0.0;     // N / (m g) at the samples (m nominal)
  double max_friction_ratio = 0.0;   // |F/N| at the samples
  double max_output_error = 0.0;     // max |y| at the samples (rad)
};
// Throws std::invalid_argument on bad settings.
TrackingStep trackingStep(const Rabbit& rabbit, const Gait& gait, const TrackingSettings& settings, const Vec10& x0);

struct TrackingFixedPoint {
  bool converged = false;
  std::string message;
  int iterations = 0;
  double residual = 0.0;                 // max |P(x*) - x*|
  Vec10 x_star;                          // fixed point (post-impact state)
  double distance_to_guess = 0.0;  // max |x* - x_guess| (the zero dynamics orbit's x+ in gait check)
  std::vector<double> eigenvalue_moduli; // of DP(x*), descending
  Eigen::VectorXcd eigenvalues;
  TrackingStep step;                     // the step from x*
};
// Newton from x_guess (e.g. the zero dynamics orbit's post-impact state).
TrackingFixedPoint trackingFixedPoint(const Rabbit& rabbit, const Gait& gait, const TrackingSettings& settings,
                                      const Vec10& x_guess);

}  // namespace rcbf::walking
