#pragma once
// RABBIT tracking a gait, as the controllers' nominal model (control/system.hpp AffineSystem):
//   state x = [q; dq] (10) of the pinned stance (rabbit.hpp), outputs y = H0 q - h_d(s) (virtual_constraints.hpp,
//   eq. 2), model-dependent constraints = the three contact rows of contact.hpp (eq. 12, optional), and any
//   number of extra barriers (e.g. the footstep barriers h1, h2, h3) plugged in through StanceBarrier.
// The torque limits |u_i| <= torque_limit are model-free (Remark 2): they are not rows of Acu but the
// controller's input bounds; set them with applyTorqueBounds().
//
// Model / Data (Crocoddyl's createData, Pinocchio's Model / Data): the model and its barriers are immutable after
// construction and may be shared between threads (const& or shared_ptr<const>); each thread evaluates with its own
// RabbitControlData from model.createData(), which holds the dynamics workspace, the outputs, the barriers'
// context and one StanceBarrierData per barrier.
//
// Plugging in a barrier:
//   1. derive from StanceBarrier; count() is the number of rows it adds, evaluate(data, ctx, ...) writes its rows
//      from the StanceContext (q, dq, D^-1 B, D^-1 H, the swing foot state, the outputs); a barrier with scratch
//      derives its data from StanceBarrierData and returns it from createData() (the model's data owns it);
//   2. model.addBarrier(std::make_shared<const MyBarrier>(...)) before the controller is built and before any
//      createData() (dimensions() grows by count(); barriers keep the order in which they were added, rows of
//      AffineTerms::h / Lfh / Lgh);
//   3. a barrier that depends on the step (the next stone) is immutable too: its owner builds a new barrier and a
//      new model for each step (FootstepStanceBarrier takes the stone's window in its constructor).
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

class StanceBarrier;

// The per-thread scratch of one StanceBarrier (created by its createData(), owned by the model's data). The base
// class is what a barrier without scratch uses.
class StanceBarrierData {
 public:
  explicit StanceBarrierData(const StanceBarrier& owner) : owner_(&owner) {}
  virtual ~StanceBarrierData() = default;
  StanceBarrierData(const StanceBarrierData&) = delete;
  StanceBarrierData& operator=(const StanceBarrierData&) = delete;
  bool createdBy(const StanceBarrier& barrier) const { return owner_ == &barrier; }

 private:
  const StanceBarrier* owner_;
};

// Extra relative-degree-one safety functions h_j(x) >= 0 with h_j' = Lfh_j + Lgh_j u. Immutable; evaluate() keeps
// its scratch in `data`.
class StanceBarrier {
 public:
  virtual ~StanceBarrier() = default;
  virtual int count() const = 0;
  // Name of row i for logs (e.g. "h1").
  virtual std::string name(int i) const = 0;
  // A new data object for this barrier (the default: an empty StanceBarrierData).
  virtual std::unique_ptr<StanceBarrierData> createData() const { return std::make_unique<StanceBarrierData>(*this); }
  // Writes rows 0..count()-1: h(i), Lfh(i), Lgh.row(i) (1 x 4, per N m), with `data` from this barrier's createData().
  virtual void evaluate(StanceBarrierData& data, const StanceContext& ctx, Eigen::Ref<Eigen::VectorXd> h,
                        Eigen::Ref<Eigen::VectorXd> Lfh, Eigen::Ref<Eigen::MatrixXd> Lgh) const = 0;
};

struct RabbitControlSettings {
  bool contact_constraints = true;  // add the three contact rows (eq. 12) to Acu, bcu
  double min_normal_fraction = 0.1; // delta_N = fraction * m g (m: nominal mass)
  double friction = 0.8;            // k_f
  double pull_mass = 0.0;           // kg, N >= delta_N + pull_mass stanceFootPull(x) (contact.hpp); 0: none
  double torque_limit = 150.0;      // N m, model-free input bound |u_i| <= torque_limit (Remark 2)
};

class RabbitControlModel;

// The scratch of one RabbitControlModel for one thread (RabbitControlModel::createData()). After evaluate(), `ctx`
// holds what the barriers saw at that state (for logs and tests); `ctx.outputs` points to `outputs`.
struct RabbitControlData final : control::SystemData {
  explicit RabbitControlData(const RabbitControlModel& model);
  RabbitWorkspace ws;                                      // pinned dynamics D, H, kinematics
  OutputTerms outputs;                                     // y, dy, Lf2y, LgLfy and the phase
  StanceContext ctx;                                       // what the barriers see
  std::vector<std::unique_ptr<StanceBarrierData>> barriers;  // one per barrier, in order
};

class RabbitControlModel final : public control::AffineSystem {
 public:
  // Keeps references to `nominal` (must outlive this object) and a copy of the gait. Throws
  // std::invalid_argument on a bad gait (validateGait) or settings (contactLimits, torque_limit <= 0).
  RabbitControlModel(const Rabbit& nominal, const Gait& gait, const RabbitControlSettings& settings = {});

  // Appends the rows of `barrier` (see the header comment). Not thread-safe; call before building controllers and
  // before createData() (a data object created earlier has no data for this barrier: evaluate() throws).
  void addBarrier(std::shared_ptr<const StanceBarrier> barrier);
  // Names of all barrier rows, in order.
  std::vector<std::string> barrierNames() const;

  // n_state = 10, n_outputs = n_inputs = 4, n_barriers = sum of count(), n_constraints = 3 or 0.
  control::Dimensions dimensions() const override;
  // A RabbitControlData for this model and its barriers.
  std::unique_ptr<control::SystemData> createData() const override;
  // y, dy, Lf2y, LgLfy (eq. 2), contact rows (eq. 12), barrier rows at x = [q; dq]. `data` must come from this
  // model's createData() (a RabbitControlData; std::invalid_argument otherwise); data.ctx is what the barriers saw.
  void evaluate(control::SystemData& data, const Eigen::VectorXd& x, control::AffineTerms& out) const override;

  // Sets u_min = -torque_limit, u_max = +torque_limit (size 4) in `settings`.
  void applyTorqueBounds(control::ControllerSettings& settings) const;

  const Rabbit& rabbit() const { return rabbit_; }
  const Gait& gait() const { return gait_; }
  const RabbitControlSettings& settings() const { return settings_; }
  const ContactLimits& contactLimits() const { return limits_; }
  const std::vector<std::shared_ptr<const StanceBarrier>>& barriers() const { return barriers_; }

 private:
  const Rabbit& rabbit_;
  Gait gait_;
  RabbitControlSettings settings_;
  ContactLimits limits_;
  std::vector<std::shared_ptr<const StanceBarrier>> barriers_;
  int barrier_rows_ = 0;
};

}  // namespace rcbf::walking
