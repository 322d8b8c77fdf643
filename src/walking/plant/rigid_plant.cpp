// The rigid plant: RabbitSystem under the hybrid simulator, one held input per advance().
#include "rcbf/walking/plant/rigid_plant.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rcbf::walking {
namespace {

RabbitSystemSettings systemSettings(const PlantSetup& s, const double* stance_x, const double* stance_z) {
  RabbitSystemSettings r;
  r.guard = s.guard;
  r.impact.friction = s.impact_friction;
  if (s.terrain && s.terrain->heights) {
    const Terrain* t = s.terrain;
    r.ground = [t, stance_x, stance_z](double dx) { return t->surfaceAt(*stance_x + dx) - *stance_z; };
  }
  return r;
}

hybrid::SimulationSettings simulationSettings(const PlantSetup& s) {
  hybrid::SimulationSettings ss;
  ss.t_final = std::numeric_limits<double>::max();  // the walk owns the clock
  ss.rtol = s.rtol;
  ss.atol = s.atol;
  ss.max_events = s.max_events;
  return ss;
}

}  // namespace

RigidPlant::RigidPlant(const PlantSetup& setup)
    : truth_(*setup.truth),
      system_(*setup.truth, systemSettings(setup, &stance_x_, &stance_z_), setup.mirror),
      impact_friction_(setup.impact_friction),
      terrain_(setup.terrain && setup.terrain->heights ? setup.terrain : nullptr),
      u_(Eigen::VectorXd::Zero(kNu)) {
  sim_ = std::make_unique<hybrid::Simulator>(system_, simulationSettings(setup));
}

RigidPlant::~RigidPlant() = default;

void RigidPlant::reset(double t, const Vec10& x, double stance_x) {
  if (&system_.rabbit() != &truth_)
    throw std::logic_error("RigidPlant::reset: a plant that has switched to its mirror cannot be reset");
  sim_->start(t, x);
  x_ = x;
  stance_x_ = stance_x;
  stance_z_ = terrain_ ? terrain_->surfaceAt(stance_x) : 0.0;
}

PlantStep RigidPlant::advance(const Vec4& u, double t_stop) {
  PlantStep r;
  // The ground reaction of the held input at the sampled state, on the model of the current stance.
  const Vec2 lambda = groundReactionForce(system_.rabbit(), ws(), x_, u);
  r.contact.force = lambda;
  r.contact.normal_min = lambda[1];
  r.contact.ratio_max = std::abs(lambda[0] / lambda[1]);
  u_ = u;
  const hybrid::StepResult s = sim_->step(u_, t_stop);
  r.t = s.t;
  x_ = sim_->state();
  switch (s.kind) {
    case hybrid::StepResult::Kind::Reached: return r;
    case hybrid::StepResult::Kind::Failure:
      r.status = PlantStep::Status::Failure;
      r.message = s.message + " at t = " + std::to_string(s.t);
      return r;
    case hybrid::StepResult::Kind::Event:
    case hybrid::StepResult::Kind::InvalidReset: break;
  }
  // kImpactDiagnostics: step_length, impulse_F, impulse_N, liftoff_velocity, friction_ok, liftoff_ok.
  double d[6];
  for (int i = 0; i < 6; ++i) d[i] = s.reset.diagnostics.at(static_cast<std::size_t>(i)).second;
  Touchdown td;
  td.t = s.t;
  td.x_minus = s.x_minus;
  td.x_plus = s.kind == hybrid::StepResult::Kind::Event ? Vec10(s.reset.x_plus) : Vec10(s.x_minus);
  td.step_length = d[0];
  td.foot_x = stance_x_ + td.step_length;
  td.valid = s.reset.valid;
  double top = 0.0;
  if (terrain_) {
    const double z = swingFoot(system_.rabbit(), ws(), td.x_minus).p.y();  // before the impact's relabelling
    top = terrain_->surfaceAt(td.foot_x);
    td.foot_z = stance_z_ + z;
    if (td.foot_z < top - kStubTolerance) {
      td.stubbed = true;
      td.valid = false;
      td.value = td.foot_z;
      td.limit = top;
      td.margin = td.foot_z - top;
      td.reason = "the swing foot struck a stone's face below its top";
      r.status = PlantStep::Status::Stopped;
      r.touchdown = td;
      return r;
    }
  }
  if (!td.valid) {
    // Margin: the lift-off velocity if the old stance foot does not lift off, else friction - |F_imp / N_imp|.
    const bool liftoff_ok = d[5] != 0.0;
    const double ratio = std::abs(d[1] / d[2]);
    td.value = liftoff_ok ? ratio : d[3];
    td.limit = liftoff_ok ? impact_friction_ : 0.0;
    td.margin = liftoff_ok ? impact_friction_ - ratio : d[3];
    td.reason = s.reset.reason;
    r.status = PlantStep::Status::Stopped;
  } else {
    stance_x_ = td.foot_x;
    if (terrain_) stance_z_ = top;
  }
  r.touchdown = td;
  return r;
}

}  // namespace rcbf::walking
