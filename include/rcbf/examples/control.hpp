#pragma once
// Two small closed-loop examples of the controllers (run by `rcbf example NAME`):
//  - "point-mass": a planar point mass m p'' = u + F driven towards a target behind the wall p_x <= x_wall
//    (position barrier of relative degree two, eq. 20); uncertain mass and an unknown constant force F.
//  - "acc": adaptive cruise control after Ames et al. (the paper's ref. [11]): speed tracking of v_d through the
//    output y = integral of (v - v_d) (relative degree two), headway barrier h = z - T_h v >= 0, input limits
//    |u| <= 0.3 m g; uncertain mass and rolling / aerodynamic drag.
// The controller sees only the nominal model; the simulation (rcbf::hybrid, CVODE, zero-order hold at the control
// period) integrates the true model. The robust controller's uncertainty bounds are estimated with
// estimateUncertainty() over a family of true models spanning the configured ranges (see docs/control.md).
#include "rcbf/control/controller.hpp"

#include <string>
#include <vector>

namespace rcbf::control {

struct ExampleConfig {
  std::string name = "point-mass";  // "point-mass" or "acc"
  Mode mode = Mode::Nominal;
  BarrierKind barrier = BarrierKind::Exponential;
  double t_final = 0.0;       // s; 0 = the example's default (point-mass 8 s, acc 40 s)
  double dt = 0.0;            // s, control period; 0 = default (point-mass 1e-3, acc 1e-2)
  // The true model (must lie in the ranges below for the robust guarantee):
  double mass_factor = 1.2;   // m_true / m_nominal
  double force_x = 0.8;       // point-mass: unknown force [N] (nominal 0)
  double force_y = -0.4;
  double drag_factor = 0.5;   // acc: true drag coefficients / nominal
  // The uncertainty family the bounds are estimated over:
  double mass_factor_min = 0.8, mass_factor_max = 1.25;
  double force_max = 1.0;     // point-mass: |F_x|, |F_y| <= force_max
  double drag_factor_min = 0.5, drag_factor_max = 1.5;
  double margin = 1.1;        // EstimatorSettings::margin
  // point-mass target (default behind the wall: the barrier is active at the end)
  double target_x = 1.5, target_y = 0.5;

  // Throws rcbf::InputError naming the field (unknown name, non-positive dt, true model outside the family...).
  void validate() const;
};

// One row per control sample.
struct ExampleSample {
  double t = 0.0;
  Eigen::VectorXd x, u, mu;
  double V = 0.0;
  double safety = 0.0;        // the safety function: g = x_wall - p_x (point-mass), h = z - T_h v (acc)
  double cbf_h = 0.0;         // the CBF's h (eq. 20 for the point mass; equals safety for acc)
  double barrier_margin = 0.0, clf_margin = 0.0;
  double tracking_error = 0.0;  // |p - target| (point-mass), |v - v_d| (acc)
  Fallback fallback = Fallback::None;
  qp::Status status = qp::Status::Solved;
};

struct ExampleSummary {
  double min_barrier = 0.0;        // least safety function value over the run
  double min_cbf_h = 0.0;          // least CBF h value
  double max_abs_input = 0.0;      // max |u_i| over the run
  double input_limit = 0.0;        // the (symmetric) input bound
  int qp_fallbacks = 0;            // samples with Fallback != None
  double max_du = 0.0;             // largest |u_k - u_(k-1)| (inf-norm) between consecutive samples (Remark 4)
  int du_sign_changes = 0;         // sign changes of du_i with |du_i| > 1e-6 * input_limit, all inputs
  double final_tracking_error = 0.0;
  double tail_tracking_error = 0.0;  // max tracking error over the last 25 % of the run
  double control_step_median_us = 0.0;
  long samples = 0;
  std::string stop_reason;
  UncertaintyBounds bounds;        // the bounds given to the robust controller (estimated for every run)
};

struct ExampleRun {
  ExampleConfig config;            // with defaults filled in
  std::vector<std::string> state_names, input_names;
  std::vector<ExampleSample> samples;
  ExampleSummary summary;
};

// The example names: {"point-mass", "acc"}.
std::vector<std::string> exampleNames();
// Runs one example end to end (estimate bounds, build the controller, simulate).
ExampleRun runExample(const ExampleConfig& config);

}  // namespace rcbf::control
