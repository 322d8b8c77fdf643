// The MuJoCo plant behind the Plant interface, and the plant factory.
#include "rcbf/walking/experiment/mujoco_walk_plant.hpp"

#include "rcbf/walking/experiment/rigid_plant.hpp"

#include <cmath>
#include <stdexcept>

namespace rcbf::walking {

MujocoWalkPlant::MujocoWalkPlant(const PlantSetup& setup)
    : plant_(*setup.truth, setup.config.mujoco, setup.guard) {}

void MujocoWalkPlant::reset(double t, const Vec10& x, double stance_x) {
  plant_.reset(x, 1, plant_.groundedFoot(x, stance_x), t);
  stance_x_ = stance_x;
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
    r.contact.slip = m.stanceFoot().slip;
    r.contact.swing_contact = m.swingFoot().contact_substeps > 0;
    if (m.touchdown) {
      Touchdown td;
      td.t = t0 + (m.touchdown_substep + 1) * plant_.settings().timestep;
      td.x_plus = m.x;
      td.x_minus << relabel(m.x.head<kNq>()), relabel(m.x.tail<kNq>());
      td.foot_x = m.stance_foot.x();
      td.step_length = td.foot_x - stance_x_;
      stance_x_ = td.foot_x;
      r.touchdown = td;
    }
  } catch (const std::runtime_error& e) {  // MuJoCo diverged (bad qpos / qvel / qacc)
    r.status = PlantStep::Status::Failure;
    r.t = time();
    r.message = e.what();
  }
  return r;
}

std::unique_ptr<Plant> makePlant(const PlantSetup& setup) {
  if (!setup.truth) throw std::invalid_argument("makePlant: no true model");
  switch (setup.config.kind) {
    case PlantKind::kRigid: return std::make_unique<RigidPlant>(setup);
    case PlantKind::kMujoco: return std::make_unique<MujocoWalkPlant>(setup);
  }
  throw std::invalid_argument("makePlant: unknown plant kind");
}

}  // namespace rcbf::walking
