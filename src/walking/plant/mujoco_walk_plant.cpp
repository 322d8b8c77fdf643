// The MuJoCo plant behind the Plant interface, and the plant factory.
#include "rcbf/walking/plant/mujoco_walk_plant.hpp"


#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rcbf::walking {
namespace {

// s, the longest a bouncing landing lasts as an impact. On a stiff, under-damped contact (solref [0.002, 0.5]) the
// foot landing at 0.55 m/s bounces off at 0.15 m/s, lands again 30 ms later and comes to rest after 3 bounces, 48 ms
// after the touch-down (seed 1 run 0); a tenth of a second is twice that and an eighth of a step.
constexpr double kImpactMax = 0.1;

}  // namespace

MujocoWalkPlant::MujocoWalkPlant(const PlantSetup& setup)
    : plant_(*setup.truth, setup.config.mujoco, setup.guard,
             setup.terrain && setup.terrain->heights ? setup.terrain : nullptr),
      terrain_(setup.terrain && setup.terrain->heights ? setup.terrain : nullptr),
      impact_duration_(5.0 * setup.config.mujoco.timeconst), dampratio_(setup.config.mujoco.dampratio) {}

void MujocoWalkPlant::reset(double t, const Vec10& x, double stance_x) {
  // MuJoCo's contact pushes only at a penetration: a sphere put exactly on the ground carries nothing in the first
  // substep (a lift-off by the criteria). Put it at the depth where its normal force is the robot's weight m g
  // (bisection on the depth over [0, 1 cm]; at the default contact: 0.22 mm unloaded, 0.34 mm with 15 kg).
  const double weight = plant_.rabbit().totalMass() * plant_.rabbit().description().gravity;
  const double top = terrain_ ? terrain_->surfaceAt(stance_x) : 0.0;
  auto ground = [top, this](double depth) { return terrain_ ? top - depth : -depth; };
  bool roll = false;  // the stance sphere's lowest point at rest (rolling) instead of the model foot point
  auto place = [&](const Vec10& xs, double depth) {
    plant_.reset(xs, 1, plant_.groundedFoot(xs, stance_x, ground(depth)), t);
    if (!roll) return;
    const Vec2 v = plant_.lowestPointVelocity(1);
    const Vec7 qf = plant_.qFloating();
    Vec7 vf = plant_.vFloating();
    vf[0] -= v[0];
    vf[1] -= v[1];
    plant_.setState(qf, vf, 1, t);
  };
  auto settle = [&](const Vec10& xs) {
    double lo = 0.0, hi = 0.01;
    for (int i = 0; i < 50; ++i) {
      const double depth = 0.5 * (lo + hi);
      place(xs, depth);
      (plant_.measure().feet[0].force_last[1] < weight ? lo : hi) = depth;
    }
    place(xs, hi);
    return hi;
  };
  Vec10 xs = x;
  depth_ = settle(xs);
  // The other foot is the old stance foot of the impact the start state follows: both model foot points are on the
  // ground there, but the spheres are not (a sphere's lowest point is r (1 - cos theta_tibia) below its foot point,
  // so the more inclined tibia's sphere is that much deeper: 0.6 mm deeper than the stance sphere at the post-impact
  // state of the touch-down library's 0.45 m gait, tibias at 0.32 and -0.21 rad, with a 2 cm foot). Where the
  // contact pushes that sphere (its spring beats its damping on the foot's lift-off speed: a stiff, under-damped
  // contact) it fires the robot off the ground in the first substep (43 kN at solref [0.002, 0.5]), whereas the
  // impact map's old stance foot carries nothing. There the start is made consistent with the contact:
  //  - the swing foot is raised, by the swing leg's joints alone, by the least height at which it carries nothing
  //    (bisection over [0, 1 cm]);
  //  - the stance sphere rolls: its lowest point at rest instead of the model foot point (the hip's velocity shifted
  //    by that point's velocity, the joint rates unchanged). The foot point at rest moves the lowest point by
  //    r theta_tibia' (~7 mm/s up at the start), which such a contact, whose equilibrium depth is a few micrometres,
  //    cannot absorb: the sphere unloads and lifts off within 2 ms;
  //  - the stance depth is found again; twice, ending on the swing foot.
  // On an under-damped contact (damping ratio < 1) that does not push the old stance sphere the stance sphere rolls
  // and is settled again all the same: such a contact rings on the lowest point's motion (at solref [0.02, 0.5] the
  // old start lost 9 of 100 runs to lift_off 24-29 ms in). On a critically or over-damped contact that does not push
  // it (the project's solref [0.005, 1], MuJoCo's [0.02, 1]) nothing changes.
  swing_lift_ = 0.0;
  const bool pushed = plant_.measure().feet[1].force_last[1] > 0.0;
  if (pushed || dampratio_ < 1.0) {
    roll = true;
    RabbitWorkspace ws(plant_.rabbit());
    for (int round = 0; round < 2; ++round) {
      if (pushed) {
        double lo = 0.0, hi = 0.01;
        for (int i = 0; i < 50; ++i) {
          const double lift = 0.5 * (lo + hi);
          xs.head<5>() = liftSwingFoot(plant_.rabbit(), ws, x.head<5>(), lift);
          place(xs, depth_);
          (plant_.measure().feet[1].force_last[1] > 0.0 ? lo : hi) = lift;
        }
        swing_lift_ = hi;
        xs.head<5>() = liftSwingFoot(plant_.rabbit(), ws, x.head<5>(), hi);
      }
      if (round == 0) depth_ = settle(xs);
    }
    place(xs, depth_);
  }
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
      impact_start_ = td.t;
      impulse_.setZero();
    }
    if (impact_until_ >= t0) {
      // In an impact: the landing foot's impulse (from the touch-down substep on: the stance foot of the period's
      // substeps after it; before it the stance mean is the old foot's, so take the landing foot's own mean).
      r.contact.in_impact = true;
      impulse_ += (m.touchdown ? m.stanceFoot().force_mean : m.stance_force_mean) * period;
      // A landing foot that bounces (it lost contact in a substep of this period after the touch-down's) has not
      // come to rest: its contact's step response starts again, so the impact lasts impact_duration from the end of
      // this period, up to kImpactMax after the touch-down. An impact without a bounce ends as before.
      const double latest = std::max(impact_start_ + impact_duration_, impact_start_ + kImpactMax);
      if (!m.touchdown && m.stance_lost && r.t < latest) impact_until_ = std::min(r.t + impact_duration_, latest);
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
