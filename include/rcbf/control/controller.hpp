#pragma once
// The QP controllers of the paper for any system of system.hpp:
//   Mode::Nominal   CLF-QP (13) / CBF-CLF-QP (18) with constraints (14), or its VIOL form (48)
//   Mode::RobustClf robust CLF-QP (42): robust CLF rows (40-41), nominal barrier and constraint rows
//   Mode::Robust    unified robust CBF-CLF-QP with robust constraints (59): rows (40-41), (52-58) and the
//                   same construction for every constraint row
// Decision variables  [mu (m), d (1 nominal / 2 robust), mu_b (n_b, VIOL only), mu_c (k, VIOL only)];
// cost  mu'mu + p d^2  (13) or  mu'mu + p1 d1^2 + p2 d2^2  (42, 59).
// Model-free input bounds u_min <= u* + L^-1 mu <= u_max (Remark 2) are hard rows, never robustified.
// An infeasible QP triggers a deterministic fallback (see Fallback); u is never NaN and always within bounds.
#include "rcbf/control/barrier.hpp"
#include "rcbf/control/clf.hpp"
#include "rcbf/control/io_linearization.hpp"
#include "rcbf/control/system.hpp"
#include "rcbf/control/uncertainty.hpp"
#include "rcbf/qp/problem.hpp"
#include "rcbf/qp/solver.hpp"

#include <memory>
#include <string>
#include <vector>

namespace rcbf::control {

// The QP's form (what it robustifies). Its user-facing names are the experiment's controller kinds
// (walking/walk/controller_kind.hpp: nominal, robust-clf, robust; controlMode() maps them here).
enum class Mode { Nominal, RobustClf, Robust };

struct ControllerSettings {
  Mode mode = Mode::Nominal;
  double eps = 0.1;                 // RES-CLF eps in (0, 1), eq. (9)
  Eigen::MatrixXd Q;                // CARE weight 2m x 2m, SPD; empty = identity
  double p = 1e2;                   // CLF slack weight, eqs. (13, 18, 48)
  double p1 = 1e2, p2 = 1e2;        // robust CLF slack weights, eqs. (42, 59)
  std::vector<BarrierSettings> barriers;  // one per barrier (size n_b); empty = all default
  bool viol = true;                 // true: mu_b, mu_c as decision variables with VIOL equality rows (43, 48, 59);
                                    // false: the same rows substituted into mu (18-19, 14) - identical solution
  Eigen::VectorXd u_min, u_max;     // model-free input bounds (size m, or empty = none), Remark 2
  double fallback_weight = 1e6;     // weight of the violation slacks in the fallback QP
  double min_rcond = 1e-12;         // decoupling-matrix invertibility threshold
  qp::Settings qp;                  // solver settings
  bool timing = false;              // fill ControlResult::timing (six clock reads a step; off: none)

  // Throws std::invalid_argument naming the field (eps out of (0,1), p <= 0, sizes, u_min > u_max, ...).
  void validate(const Dimensions& dims) const;
};

// What happened when the main QP was not solved.
enum class Fallback {
  None,        // main QP solved
  SlackQp,     // main QP infeasible / failed: solved  min mu'mu + W |s|^2  with every barrier and constraint
               // row relaxed by s >= 0, the CLF rows dropped and the input bounds kept hard (always feasible):
               // the least (W-weighted) violation of the safety rows with the least effort
  Saturation,  // the slack QP failed too: u = clamp(u*, u_min, u_max), mu = L (u - u*)
};
const char* toString(Fallback f);

// Wall time of each phase of one control step (ControllerSettings::timing), s. The phases are compute()'s, in
// order: the terms' validation, the per-state terms (I/O linearisation, CLF, barrier and constraint data), the main
// QP's set-up, the QP solve (with its fallbacks), the applied input and margins.
struct ControlTiming {
  double validate = 0.0, terms = 0.0, build = 0.0, solve = 0.0, finish = 0.0;
  double total() const { return validate + terms + build + solve + finish; }
};

// Output of one control step (sizes fixed at construction; filled without allocation).
// Margins are >= 0 when the row holds: on the nominal model in Mode::Nominal, in the worst case over the
// uncertainty bounds in the robust modes.
struct ControlResult {
  Eigen::VectorXd u;                  // m, applied input (within u_min, u_max)
  Eigen::VectorXd mu;                 // m, virtual input of the I/O linearisation, eq. (3)
  Eigen::VectorXd u_star;             // m, eq. (4)
  Eigen::VectorXd d;                  // CLF slack(s): size 1 (Nominal) or 2 (robust modes)
  Eigen::VectorXd mu_b;               // n_b, barrier virtual inputs B' = A_b mu + b_b (eq. 43)
  Eigen::VectorXd mu_c;               // k, constraint virtual inputs Acu u - bcu = A_c mu + b_c
  Eigen::VectorXd fallback_slack;     // n_b + k, violation slacks of Fallback::SlackQp (zero otherwise)
  qp::Status status = qp::Status::InvalidInput;  // status of the main QP
  int qp_iterations = 0;
  Fallback fallback = Fallback::None;
  // CLF
  double V = 0.0;                     // V_eps(eta), eq. (9)
  double clf_margin = 0.0;            // -(psi0 + psi1 mu) (nominal) or -(psi0_max + psi1^p,n mu) (worst of both)
  // Barriers
  Eigen::VectorXd barrier_h;          // n_b, h_j(x)
  Eigen::VectorXd barrier_B;          // n_b, B_j (1/h or -h)
  Eigen::VectorXd barrier_margin;     // n_b, kappa - B' (nominal) or its worst case (57-58)
  Eigen::VectorXi barrier_exponential_fallback;  // n_b, 1 if a Reciprocal barrier used the exponential row
  // Model-dependent constraints, eq. (12)
  Eigen::VectorXd constraint_value;   // k, Acu u - bcu (nominal model)
  Eigen::VectorXd constraint_margin;  // k, -(value) nominal or worst case
  // Model-free input bounds
  Eigen::VectorXd input_margin;       // m, min(u - u_min, u_max - u) (+inf without bounds)
  ControlTiming timing;               // ControllerSettings::timing only (zero otherwise)
};

// Owns the controller's fixed data (dims, settings, RES-CLF, bounds) and its workspace (QP data, solver,
// scratch). compute() allocates nothing after construction. Not thread-safe: one Controller per thread.
class Controller {
 public:
  // Throws std::invalid_argument (via validate) on bad dims / settings / bounds.
  Controller(const Dimensions& dims, const ControllerSettings& settings,
             const UncertaintyBounds& bounds = UncertaintyBounds());
  ~Controller();
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;

  // One control step from the nominal model's terms at the current state (validated: sizes, finiteness).
  const ControlResult& compute(const AffineTerms& nominal_terms);
  // Convenience: evaluates `nominal` at x with `data` (from nominal.createData(); x must be finite and of length
  // n_state), then compute(terms).
  const ControlResult& compute(const AffineSystem& nominal, SystemData& data, const Eigen::VectorXd& x);

  void setBounds(const UncertaintyBounds& bounds);  // validated
  const UncertaintyBounds& bounds() const;
  const ControllerSettings& settings() const;
  const Dimensions& dimensions() const;
  const ResClf& clf() const;
  const ControlResult& result() const;
  // The main QP of the last step (for inspection / cross-checks).
  const qp::Problem& lastProblem() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcbf::control
