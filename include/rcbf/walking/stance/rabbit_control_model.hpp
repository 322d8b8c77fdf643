#pragma once
// RABBIT tracking a gait, as the controllers' nominal model (control/system.hpp AffineSystem):
//   state x = [q; dq] (10) of the pinned stance (rabbit.hpp), outputs y = H0 q - h_d(s) (virtual_constraints.hpp,
//   eq. 2), model-dependent constraints = the three contact rows of contact.hpp (eq. 12, optional), and any
//   number of extra barriers (e.g. the footstep barriers h1, h2, h3) plugged in through StanceBarrier.
// The torque limits |u_i| <= torque_limit are model-free (Remark 2): they are not rows of Acu but the
// controller's input bounds; set them with applyTorqueBounds().
//
// Plugging in a barrier:
//   1. derive from StanceBarrier; count() is the number of rows it adds, evaluate() writes its rows from the
//      StanceContext (q, dq, D^-1 B, D^-1 H, the swing foot state, the outputs);
//   2. model.addBarrier(std::make_shared<MyBarrier>(...)) before the controller is built (dimensions() grows by
//      count(); barriers keep the order in which they were added, rows of AffineTerms::h / Lfh / Lgh);
//   3. a barrier that depends on the step (the next stone) is updated by its owner between steps (e.g. from the
//      simulator's impact observer); evaluate() itself is const and called from the control loop.
// For a position barrier g(r) of the swing foot, footstep_barriers.hpp relativeDegreeTwoRow(g, ctx.swing, ...)
// gives the eq. (20) row directly from StanceContext::swing.
#include "rcbf/control/system.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/robot/contact.hpp"
#include "rcbf/walking/stance/footstep_barriers.hpp"

#include <memory>
#include <string>
#include <vector>

namespace rcbf::control {
struct ControllerSettings;
}

namespace rcbf::walking {

// What a barrier sees at one state (all on the nominal model).
struct StanceContext {
  Vec5 q, dq;
  const OutputTerms* outputs = nullptr;  // y, dy, Lf2y, LgLfy and the phase at this state
  SwingFootState swing;                  // swing foot r, r', J, J'dq and D^-1 B, D^-1 H (ddq = Dinv_B u - Dinv_H)
};

// Extra relative-degree-one safety functions h_j(x) >= 0 with h_j' = Lfh_j + Lgh_j u.
class StanceBarrier {
 public:
  virtual ~StanceBarrier() = default;
  virtual int count() const = 0;
  // Name of row i for logs (e.g. "h1").
  virtual std::string name(int i) const = 0;
  // Writes rows 0..count()-1: h(i), Lfh(i), Lgh.row(i) (1 x 4, per N m).
  virtual void evaluate(const StanceContext& ctx, Eigen::Ref<Eigen::VectorXd> h, Eigen::Ref<Eigen::VectorXd> Lfh,
                        Eigen::Ref<Eigen::MatrixXd> Lgh) const = 0;
};

struct RabbitControlSettings {
  bool contact_constraints = true;  // add the three contact rows (eq. 12) to Acu, bcu
  double min_normal_fraction = 0.1; // delta_N = fraction * m g (m: nominal mass)
  double friction = 0.8;            // k_f
  double torque_limit = 150.0;      // N m, model-free input bound |u_i| <= torque_limit (Remark 2)
};

class RabbitControlModel final : public control::AffineSystem {
 public:
  // Keeps references to `nominal` (must outlive this object) and a copy of the gait. Throws
  // std::invalid_argument on a bad gait (validateGait) or settings (contactLimits, torque_limit <= 0).
  RabbitControlModel(const Rabbit& nominal, const Gait& gait, const RabbitControlSettings& settings = {});

  // Appends the rows of `barrier` (see the header comment). Not thread-safe; call before building controllers.
  void addBarrier(std::shared_ptr<const StanceBarrier> barrier);
  // Names of all barrier rows, in order.
  std::vector<std::string> barrierNames() const;

  // n_state = 10, n_outputs = n_inputs = 4, n_barriers = sum of count(), n_constraints = 3 or 0.
  control::Dimensions dimensions() const override;
  // y, dy, Lf2y, LgLfy (eq. 2), contact rows (eq. 12), barrier rows at x = [q; dq].
  void evaluate(const Eigen::VectorXd& x, control::AffineTerms& out) const override;
  // The same, also returning the context the barriers saw (for logs and tests).
  void evaluate(const Eigen::VectorXd& x, control::AffineTerms& out, StanceContext& ctx) const;

  // Sets u_min = -torque_limit, u_max = +torque_limit (size 4) in `settings`.
  void applyTorqueBounds(control::ControllerSettings& settings) const;

  const Rabbit& rabbit() const { return rabbit_; }
  const Gait& gait() const { return gait_; }
  const RabbitControlSettings& settings() const { return settings_; }
  const ContactLimits& contactLimits() const { return limits_; }

 private:
  const Rabbit& rabbit_;
  Gait gait_;
  RabbitControlSettings settings_;
  ContactLimits limits_;
  std::vector<std::shared_ptr<const StanceBarrier>> barriers_;
  int barrier_rows_ = 0;
  // Scratch: evaluate() is const for the AffineSystem interface; one model per thread.
  mutable RabbitWorkspace ws_;
  mutable OutputTerms outputs_;
  mutable StanceContext ctx_;
};

}  // namespace rcbf::walking
