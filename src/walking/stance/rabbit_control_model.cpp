#include "rcbf/walking/stance/rabbit_control_model.hpp"

#include "rcbf/control/controller.hpp"

#include <stdexcept>
#include <string>

namespace rcbf::walking {

RabbitControlModel::RabbitControlModel(const Rabbit& nominal, const Gait& gait, const RabbitControlSettings& settings)
    : rabbit_(nominal),
      gait_(gait),
      settings_(settings),
      limits_(walking::contactLimits(nominal, settings.min_normal_fraction, settings.friction)) {
  if (!(settings.pull_mass >= 0.0))
    throw std::invalid_argument("rabbit control model: pull_mass must be >= 0 kg, got " +
                                std::to_string(settings.pull_mass));
  limits_.pull_mass = settings.pull_mass;
  validateGait(gait_);
  if (!(settings.torque_limit > 0.0))
    throw std::invalid_argument("rabbit control model: torque_limit must be > 0 N m, got " +
                                std::to_string(settings.torque_limit));
}

RabbitControlData::RabbitControlData(const RabbitControlModel& model) : control::SystemData(model), ws(model.rabbit()) {
  ctx.outputs = &outputs;
  ctx.swing.J.setZero(2, kNq);
  ctx.swing.Dinv_B.setZero(kNq, kNu);
  ctx.swing.Dinv_H.setZero(kNq);
  barriers.reserve(model.barriers().size());
  for (const auto& b : model.barriers()) barriers.push_back(b->createData());
}

std::unique_ptr<control::SystemData> RabbitControlModel::createData() const {
  return std::make_unique<RabbitControlData>(*this);
}

void RabbitControlModel::addBarrier(std::shared_ptr<const StanceBarrier> barrier) {
  if (!barrier) throw std::invalid_argument("rabbit control model: addBarrier: null barrier");
  if (barrier->count() < 0) throw std::invalid_argument("rabbit control model: addBarrier: count() < 0");
  barrier_rows_ += barrier->count();
  barriers_.push_back(std::move(barrier));
}

std::vector<std::string> RabbitControlModel::barrierNames() const {
  std::vector<std::string> names;
  for (const auto& b : barriers_)
    for (int i = 0; i < b->count(); ++i) names.push_back(b->name(i));
  return names;
}

control::Dimensions RabbitControlModel::dimensions() const {
  control::Dimensions d;
  d.n_state = kNx;
  d.n_outputs = kNu;
  d.n_inputs = kNu;
  d.n_barriers = barrier_rows_;
  d.n_constraints = settings_.contact_constraints ? 3 : 0;
  return d;
}

void RabbitControlModel::evaluate(control::SystemData& data, const Eigen::VectorXd& x, control::AffineTerms& out) const {
  if (!data.createdBy(*this))
    throw std::invalid_argument("rabbit control model: evaluate: data was not created by this model (createData())");
  // createData() of this model made it, so it is a RabbitControlData.
  RabbitControlData& d = static_cast<RabbitControlData&>(data);
  if (d.barriers.size() != barriers_.size())
    throw std::invalid_argument("rabbit control model: evaluate: data was created before the last addBarrier()");
  RabbitWorkspace& ws = d.ws;
  OutputTerms& outputs = d.outputs;
  StanceContext& ctx = d.ctx;
  if (x.size() != kNx)
    throw std::invalid_argument("rabbit control model: state must have length 10, got " + std::to_string(x.size()));
  const Vec10 xs = x;
  const Vec5 q = xs.head<5>(), dq = xs.tail<5>();
  // One pinned-dynamics evaluation and one factorisation of D for the outputs and the barriers.
  pinnedDynamics(rabbit_, ws, q, dq);
  const Cholesky5& llt = pinnedFactor(ws);
  ctx.swing.Dinv_B = llt.solve(inputMatrix());
  ctx.swing.Dinv_H = llt.solve(ws.H);
  outputDynamicsFromSolved(gait_, q, dq, ctx.swing.Dinv_B, ctx.swing.Dinv_H, outputs);
  out.y = outputs.y;
  out.dy = outputs.dy;
  out.Lf2y = outputs.Lf2y;
  out.LgLfy = outputs.LgLfy;
  if (!barriers_.empty()) {
    ctx.q = q;
    ctx.dq = dq;
    ctx.outputs = &outputs;
    const SwingFoot sf = swingFoot(rabbit_, ws, xs);
    ctx.swing.r = sf.p;
    ctx.swing.r_dot = sf.v;
    ctx.swing.J = sf.J;
    ctx.swing.Jdot_dq = sf.Jdot_dq;
  }
  if (settings_.contact_constraints) {
    const double pull = limits_.pull_mass > 0.0 ? stanceFootPull(rabbit_, q, dq) : 0.0;
    const ContactRows rows =
        contactRows(groundReaction(rabbit_, ws, xs, ctx.swing.Dinv_B, ctx.swing.Dinv_H), limits_, pull);
    out.Acu = rows.A;
    out.bcu = rows.b;
  }
  if (barriers_.empty()) return;
  int row = 0;
  for (std::size_t i = 0; i < barriers_.size(); ++i) {
    const StanceBarrier& b = *barriers_[i];
    const int n = b.count();
    b.evaluate(*d.barriers[i], ctx, out.h.segment(row, n), out.Lfh.segment(row, n), out.Lgh.middleRows(row, n));
    row += n;
  }
}

void RabbitControlModel::applyTorqueBounds(control::ControllerSettings& settings) const {
  settings.u_min = Eigen::VectorXd::Constant(kNu, -settings_.torque_limit);
  settings.u_max = Eigen::VectorXd::Constant(kNu, settings_.torque_limit);
}

}  // namespace rcbf::walking
