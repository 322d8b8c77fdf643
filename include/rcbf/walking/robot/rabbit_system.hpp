#pragma once
// RABBIT's pinned-stance phase as a hybrid::HybridSystem (x = [q; dq], u = the four joint torques), and a
// simulation logger that writes the CSV columns.
//   flow:  x' = [dq; D^-1 (B u - H)]                      (docs/rabbit.md section 2, pinned stance)
//   guard: swing-foot height above the stance foot, decreasing, armed only with the foot >= min_step ahead; with a
//          ground profile (stones at different heights), its height above the ground under it
//   reset: rigid impact map + leg relabelling (impactMap); an invalid impact returns valid = false
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "rcbf/hybrid/csv_writer.hpp"
#include "rcbf/hybrid/observer.hpp"
#include "rcbf/hybrid/system.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

namespace rcbf::walking {

struct RabbitSystemSettings {
  GuardSettings guard;
  ImpactSettings impact;
  bool impacts = true;  // false: the pinned flow alone, no guard (energy checks, zero-dynamics studies)
  // The height of the ground under the swing foot relative to the stance foot (m), as a function of the swing foot's
  // horizontal offset from the stance foot (m): stepping stones at different heights (docs/rabbit.md section 7).
  // Empty: flat ground at the stance foot's height (the guard is the swing foot's height, as on flat terrain). A
  // piecewise profile makes the guard jump where the foot passes a stone's face below its top: the event is then
  // that crossing (a stub, which the plant tells from a landing on a top).
  std::function<double(double)> ground;
};

// Names of the reset diagnostics (ResetResult::diagnostics), in this order.
inline constexpr const char* kImpactDiagnostics[] = {"step_length",      "impulse_F",   "impulse_N",
                                                     "liftoff_velocity", "friction_ok", "liftoff_ok"};

// One per thread: it owns a RabbitWorkspace. `rabbit` must outlive it. With a `mirror` (the same robot with legs
// 1 and 2 swapped, walking::LinkErrors::mirrored: a plant whose two legs differ) every valid impact switches the
// model between the two, since the old swing leg becomes the stance leg (leg 1 of the model).
class RabbitSystem final : public hybrid::HybridSystem {
 public:
  explicit RabbitSystem(const Rabbit& rabbit, const RabbitSystemSettings& settings = {},
                        const Rabbit* mirror = nullptr);

  int stateSize() const override { return kNx; }
  int inputSize() const override { return kNu; }
  // x' = [dq; ddq], ddq = D(q)^-1 (B u - H(q, dq)).
  void flow(double t, const hybrid::ConstVecRef& x, const hybrid::ConstVecRef& u, hybrid::VecRef xdot) override;
  int guardCount() const override { return settings_.impacts ? 1 : 0; }
  hybrid::GuardDirection guardDirection(int) const override { return hybrid::GuardDirection::Decreasing; }
  // g = swing-foot height above the stance foot (m); with settings.ground, above the ground under the swing foot.
  void guards(double t, const hybrid::ConstVecRef& x, hybrid::VecRef g) override;
  // The crossing is an impact only with the swing foot at least guard.min_step ahead of the stance foot.
  bool guardEnabled(int i, double t, const hybrid::ConstVecRef& x) override;
  // impactMap + relabelling; diagnostics kImpactDiagnostics (m, N s, N s, m/s, 0/1, 0/1).
  hybrid::ResetResult reset(int i, double t, const hybrid::ConstVecRef& x_minus) override;

  const Rabbit& rabbit() const { return swapped_ ? *mirror_ : rabbit_; }  // the model of the current stance
  const RabbitSystemSettings& settings() const { return settings_; }
  // The workspace of the current stance's model: a plant's own evaluations at the flow's states (its ground
  // reaction at a sample) reuse the dynamics the flow computed there (pinnedDynamics skips a repeated state).
  RabbitWorkspace& ws() { return swapped_ ? *mirror_ws_ : ws_; }

 private:
  const Rabbit& rabbit_;
  RabbitSystemSettings settings_;
  RabbitWorkspace ws_;
  const Rabbit* mirror_ = nullptr;
  std::unique_ptr<RabbitWorkspace> mirror_ws_;
  bool swapped_ = false;
};

// Sample-log columns: t, step, q31 q32 q41 q42 q1, dq31 dq32 dq41 dq42 dq1, u1..u4, N, F (stance-foot ground
// reaction, N), swing_x swing_z (swing foot relative to the stance foot, m), stance_x (stance foot, world x, m).
std::vector<std::string> rabbitSampleColumns();
// Impact-log columns: t, step (index of the step that ends), step_length, impulse_F, impulse_N (N s),
// liftoff_velocity (m/s), stance_x (new stance foot, world x, m), valid (0/1), reason.
std::vector<std::string> rabbitImpactColumns();

// An Observer writing every control sample and every impact to CSV (impacts only if `impacts_csv` is not
// empty). N and F come from groundReactionForce at the sampled state and held torque. The stance foot starts at
// world x = stance_x0 and moves by the step length at every valid impact.
class RabbitLogger final : public hybrid::Observer {
 public:
  RabbitLogger(const Rabbit& rabbit, const std::string& samples_csv, const std::string& impacts_csv = "",
               double stance_x0 = 0.0);
  void onSample(const hybrid::Sample& s) override;
  void onEvent(const hybrid::Event& e) override;
  void flush();

 private:
  const Rabbit& rabbit_;
  RabbitWorkspace ws_;
  hybrid::CsvWriter samples_;
  std::unique_ptr<hybrid::CsvWriter> impacts_;
  double stance_x_;
};

}  // namespace rcbf::walking
