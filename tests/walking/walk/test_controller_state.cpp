// The controller's state on a plant whose stance foot moves (config controller.project_velocity, docs/mujoco.md
// "The controller's state"): the walk projects MuJoCo's state onto the pinned constraint before the controller and
// the post-impact correction see it; on the rigid plant (a pinned foot) the switch changes nothing, bit for bit.
#include "../../common/data_root.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace rcbf::walking;

WalkResult walk(PlantKind plant, bool project, int stones) {
  ExperimentConfig cfg = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  cfg.terrain.stones = stones;
  cfg.controller.project_velocity = project;
  cfg.plant.kind = plant;
  Walker w(cfg);
  WalkOptions o;
  o.controller = ControllerKind::Robust;
  o.load = 15.0;
  o.seed = 3;
  o.record = true;
  return w.walk(o);
}

// V at the first control sample of each step after the first (the sample right after a stance switch).
std::vector<double> firstV(const WalkResult& r) {
  std::vector<double> v;
  for (std::size_t i = 1; i < r.trajectory.size(); ++i)
    if (r.trajectory[i].step != r.trajectory[i - 1].step) v.push_back(r.trajectory[i].V);
  return v;
}

TEST(ControllerState, RigidPlantIsUnchangedBitForBit) {
  const WalkResult a = walk(PlantKind::Rigid, true, 3), b = walk(PlantKind::Rigid, false, 3);
  ASSERT_TRUE(a.success);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    ASSERT_EQ(a.trajectory[i].x, b.trajectory[i].x) << i;
    ASSERT_EQ(a.trajectory[i].u, b.trajectory[i].u) << i;
  }
}

// MuJoCo: the post-impact correction (y = y' = 0 at x+) works from the projected state, so the step starts on its
// gait (V = 0 at its first sample); from MuJoCo's raw joint rates, which still carry the landing foot's skid, the
// correction does not take and V starts at 180-570 (measured on the 10-step walk).
TEST(ControllerState, MujocoStepsStartOnTheirGaitOnlyWithTheProjection) {
  const WalkResult p = walk(PlantKind::Mujoco, true, 3), raw = walk(PlantKind::Mujoco, false, 3);
  ASSERT_TRUE(p.success) << (p.failure ? p.failure->detail : "");
  const std::vector<double> vp = firstV(p), vr = firstV(raw);
  ASSERT_EQ(vp.size(), 2u);
  ASSERT_GE(vr.size(), 1u);
  for (double v : vp) EXPECT_LT(v, 1e-9);
  for (double v : vr) EXPECT_GT(v, 50.0);
  // The controller's state is a pinned motion: its dq differs from MuJoCo's joint rates right after a touch-down.
  bool differs = false;
  for (std::size_t i = 1; i < std::min(p.trajectory.size(), raw.trajectory.size()); ++i)
    if (p.trajectory[i].step != p.trajectory[i - 1].step) {
      differs = (p.trajectory[i].x.tail<5>() - raw.trajectory[i].x.tail<5>()).norm() > 0.1;
      break;
    }
  EXPECT_TRUE(differs);
}

}  // namespace
