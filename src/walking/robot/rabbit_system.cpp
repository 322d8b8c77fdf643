#include "rcbf/walking/robot/rabbit_system.hpp"

namespace rcbf::walking {

RabbitSystem::RabbitSystem(const Rabbit& rabbit, const RabbitSystemSettings& settings, const Rabbit* mirror)
    : rabbit_(rabbit), settings_(settings), ws_(rabbit), mirror_(mirror) {
  if (mirror_) mirror_ws_ = std::make_unique<RabbitWorkspace>(*mirror_);
}

void RabbitSystem::flow(double, const hybrid::ConstVecRef& x, const hybrid::ConstVecRef& u, hybrid::VecRef xdot) {
  const Vec10 xs = x;
  const Vec4 us = u;
  xdot.head<kNq>() = xs.tail<kNq>();
  xdot.tail<kNq>() = acceleration(rabbit(), ws(), xs, us);
}

void RabbitSystem::guards(double, const hybrid::ConstVecRef& x, hybrid::VecRef g) {
  if (!settings_.ground) {
    g[0] = swingFootHeight(rabbit(), ws(), x.head<kNq>());
    return;
  }
  const Vec2 p = swingFoot(rabbit(), ws(), Vec10(x)).p;
  g[0] = p.y() - settings_.ground(p.x());
}

bool RabbitSystem::guardEnabled(int, double, const hybrid::ConstVecRef& x) {
  return guardArmed(rabbit(), ws(), Vec10(x), settings_.guard);
}

hybrid::ResetResult RabbitSystem::reset(int, double, const hybrid::ConstVecRef& x_minus) {
  const ImpactResult imp = impactMap(rabbit(), ws(), Vec10(x_minus), settings_.impact);
  if (imp.valid && mirror_) swapped_ = !swapped_;
  hybrid::ResetResult r;
  r.x_plus = imp.x_plus;
  r.valid = imp.valid;
  r.reason = imp.reason;
  r.diagnostics = {{kImpactDiagnostics[0], imp.step_length},
                   {kImpactDiagnostics[1], imp.impulse[0]},
                   {kImpactDiagnostics[2], imp.impulse[1]},
                   {kImpactDiagnostics[3], imp.liftoff_velocity},
                   {kImpactDiagnostics[4], imp.friction_ok ? 1.0 : 0.0},
                   {kImpactDiagnostics[5], imp.liftoff_ok ? 1.0 : 0.0}};
  return r;
}

std::vector<std::string> rabbitSampleColumns() {
  std::vector<std::string> c{"t", "step"};
  for (const char* n : kCoordinateNames) c.emplace_back(n);
  for (const char* n : kCoordinateNames) c.emplace_back(std::string("d") + n);
  for (const char* n : {"u1", "u2", "u3", "u4"}) c.emplace_back(n);  // u = [u31, u32, u41, u42]
  for (const char* n : {"N", "F", "swing_x", "swing_z", "stance_x"}) c.emplace_back(n);
  return c;
}

std::vector<std::string> rabbitImpactColumns() {
  return {"t", "step", "step_length", "impulse_F", "impulse_N", "liftoff_velocity", "stance_x", "valid", "reason"};
}

RabbitLogger::RabbitLogger(const Rabbit& rabbit, const std::string& samples_csv, const std::string& impacts_csv,
                           double stance_x0)
    : rabbit_(rabbit), ws_(rabbit), samples_(samples_csv, rabbitSampleColumns()), stance_x_(stance_x0) {
  if (!impacts_csv.empty()) impacts_ = std::make_unique<hybrid::CsvWriter>(impacts_csv, rabbitImpactColumns());
}

void RabbitLogger::onSample(const hybrid::Sample& s) {
  const Vec10 x = s.x;
  const Vec4 u = s.u;
  const Vec2 lambda = groundReactionForce(rabbit_, ws_, x, u);  // [F; N]
  const SwingFoot foot = swingFoot(rabbit_, ws_, x);
  samples_.add(s.t).add(static_cast<double>(s.events)).add(x).add(u);
  samples_.add(lambda[1]).add(lambda[0]).add(foot.p).add(stance_x_).endRow();
}

void RabbitLogger::onEvent(const hybrid::Event& e) {
  const double step = e.reset.diagnostic("step_length");
  if (e.reset.valid) stance_x_ += step;
  if (!impacts_) return;
  impacts_->add(e.t).add(static_cast<double>(e.index)).add(step);
  impacts_->add(e.reset.diagnostic("impulse_F")).add(e.reset.diagnostic("impulse_N"));
  impacts_->add(e.reset.diagnostic("liftoff_velocity")).add(stance_x_).add(e.reset.valid ? 1.0 : 0.0);
  impacts_->add(e.reset.reason).endRow();
}

void RabbitLogger::flush() {
  samples_.flush();
  if (impacts_) impacts_->flush();
}

}  // namespace rcbf::walking
