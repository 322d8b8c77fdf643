// The MuJoCo plant behind the Plant interface, and the plant factory.
#include "rcbf/walking/plant/mujoco_walk_plant.hpp"


#include <cmath>
#include <stdexcept>

namespace rcbf::walking {

MujocoWalkPlant::MujocoWalkPlant(const PlantSetup& setup)
    : plant_(*setup.truth, setup.config.mujoco, setup.guard,
             setup.terrain && setup.terrain->heights ? setup.terrain : nullptr),
      terrain_(setup.terrain && setup.terrain->heights ? setup.terrain : nullptr),
      impact_duration_(5.0 * setup.config.mujoco.timeconst) {}

void MujocoWalkPlant::reset(double t, const Vec10& x, double stance_x) {
  // MuJoCo's contact pushes only at a penetration: a sphere put exactly on the ground carries nothing in the first
  // substep (a lift-off by the criteria). Put it at the depth where its normal force is the robot's weight m g
  // (bisection on the depth over [0, 1 cm]; at the default contact: 0.22 mm unloaded, 0.34 mm with 15 kg).
  const double weight = plant_.rabbit().totalMass() * plant_.rabbit().description().gravity;
  double lo = 0.0, hi = 0.01;
  const double top = terrain_ ? terrain_->surfaceAt(stance_x) : 0.0;
  auto ground = [top, this](double depth) { return terrain_ ? top - depth : -depth; };
  for (int i = 0; i < 50; ++i) {
    const double depth = 0.5 * (lo + hi);
    plant_.reset(x, 1, plant_.groundedFoot(x, stance_x, ground(depth)), t);
    (plant_.measure().feet[0].force_last[1] < weight ? lo : hi) = depth;
  }
  plant_.reset(x, 1, plant_.groundedFoot(x, stance_x, ground(hi)), t);
  depth_ = hi;
  stance_x_ = stance_x;
  impact_until_ = -1.0;
  slip_ref_ = plant_.measure().stanceFoot().slip;
}

PlantStep MujocoWalkPlant::advance(const Vec4& u, double t_stop) {
  PlantStep r;
  const double t0 = time();
  try {
    const PlantMeasurement& m = plant_.advance(u, t_stop - t0);
    r.t = m.time;
    r.contact.force = m.stance_force_mean;
    r.contact.normal_min = m.stance_normal_min;
    r.contact.ratio_max = m.stance_ratio_max;
    r.contact.lifted = m.stance_lost;
    // The interval's swing foot: before a touch-down's switch, the landing foot.
    r.contact.swing_contact = (m.touchdown ? m.stanceFoot() : m.swingFoot()).contact_substeps > 0;
    const double period = r.t - t0;
    if (m.touchdown) {
      Touchdown td;
      td.t = t0 + (m.touchdown_substep + 1) * plant_.settings().timestep;
      td.x_plus = m.x;
      td.x_minus << relabel(m.x.head<kNq>()), relabel(m.x.tail<kNq>());
      td.foot_x = m.stance_foot.x();
      if (terrain_) td.foot_z = m.stance_foot.y();
      td.step_length = td.foot_x - stance_x_;
      stance_x_ = td.foot_x;
      r.touchdown = td;
      impact_until_ = td.t + impact_duration_;
      impulse_.setZero();
    }
    if (impact_until_ >= t0) {
      // In an impact: the landing foot's impulse (from the touch-down substep on: the stance foot of the period's
      // substeps after it; before it the stance mean is the old foot's, so take the landing foot's own mean).
      r.contact.in_impact = true;
      impulse_ += (m.touchdown ? m.stanceFoot().force_mean : m.stance_force_mean) * period;
      if (r.t >= impact_until_ - 1e-12) {
        ImpactEnd e;
        e.t = r.t;
        e.impulse = impulse_;
        e.old_lifted = !m.swingFoot().in_contact;
        e.skid = m.stanceFoot().slip;
        e.foot_x = m.stance_foot.x();
        r.impact_end = e;
        impact_until_ = -1.0;
        slip_ref_ = m.stanceFoot().slip;
      }
      r.contact.slip = 0.0;
    } else {
      r.contact.slip = m.stanceFoot().slip - slip_ref_;
    }
  } catch (const std::runtime_error& e) {  // MuJoCo diverged (bad qpos / qvel / qacc)
    r.status = PlantStep::Status::Failure;
    r.t = time();
    r.message = e.what();
  }
  return r;
}

}  // namespace rcbf::walking
