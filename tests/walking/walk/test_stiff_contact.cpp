// The MuJoCo plant's convergence test: with the contact made stiffer (MuJoCo's solref time constant 0.02, 0.01, 0.005,
// 0.002 s at timestep 0.5 ms, then 0.001 s at 0.25 ms; damping ratio 1) the MuJoCo walk's first step converges to the
// rigid plant's under the same controller (robust CBF-CLF-QP, 15 kg load, terrain seed 3, the committed config's gait
// library): the hip path and joint angle differences shrink at every stiffening, the step time difference never
// grows (it is resolved to a substep: two settings at the same timestep may land in the same substep).
//   hip path difference: max over the common phase of the first step (the control samples t = k T before either
//     plant's first touch-down) of |hip_mujoco - hip_rigid|, the hip in the stance foot's frame, from the measured
//     joint angles (what the controller acts on; MuJoCo's stance foot creeps by ~1 mm in this step at 0.02 s,
//     0.06 mm at 0.001 s, not counted here)
//   step time difference: |first touch-down time, mujoco - rigid| (rigid: the located impact; mujoco: the end of the
//     substep whose swing-foot normal force first exceeds plant.touchdown_force = 15 N)
// The rigid plant's pin is the limit of a stiff contact on a point foot, so the foot sphere is made small here
// (plant.foot_radius 5 mm). With the default 2 cm sphere the differences stopped shrinking below a 0.01 s time
// constant (session 6, before the exit line and the velocity projection: hip 6.4, 0.49, 0.78, 0.99, 16.5 mm); with
// both, the 2 cm foot's first step fails its friction criterion at 0.001 s / 0.25 ms (|F/N| 0.9). Our reading, not
// proven here: a sphere is not a pin (the ground pushes at its lowest point, up to r sin(theta_tibia) from the
// model's foot point), and a stiffer contact answers that mismatch harder.
// Measured with the 5 mm foot, softest -> stiffest: hip 6.5, 1.5, 0.67, 0.40, 0.15 mm; step time 5.8, 1.8, 1.3, 1.3,
// 0.53 ms (resolved to the substep: 0.5 ms, then 0.25 ms); max joint angle difference 72, 17, 6.6, 3.0, 1.5 mrad
// (printed by the test). The figure reached at the stiffest setting: hip path within 0.15 mm, step time within
// 0.53 ms. One step only: on whole 10-step walks stiffer contact is not better (docs/results.md, the sweep).
#include "../../common/data_root.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace rcbf::walking;

struct FirstStep {
  std::vector<double> t;
  std::vector<Vec2> hip;  // stance foot frame + the stance foot's world x
  std::vector<Vec5> q;
  double touchdown = NAN;
  std::string failure;
};

struct Contact {
  double timeconst, timestep;
};

FirstStep firstStep(PlantKind kind, const Contact& c) {
  ExperimentConfig cfg = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  cfg.terrain.stones = 1;  // the walk ends at the first landing
  cfg.plant.mujoco.timeconst = c.timeconst;
  cfg.plant.mujoco.timestep = c.timestep;
  cfg.plant.mujoco.dampratio = 1.0;
  cfg.plant.mujoco.foot_radius = 0.005;
  cfg.plant.kind = kind;
  Walker w(cfg);
  WalkOptions o;
  o.controller = ControllerKind::Robust;
  o.load = 15.0;
  o.seed = 3;
  o.record = true;
  const WalkResult r = w.walk(o);
  EXPECT_EQ(r.plant, kind);
  FirstStep s;
  RabbitWorkspace ws(w.nominal());  // kinematics: link lengths only, the same for every load
  for (const WalkSample& p : r.trajectory) {
    if (p.step != 0) break;
    s.t.push_back(p.t);
    s.hip.push_back(points(w.nominal(), ws, p.x.head<kNq>()).hip + Vec2(p.stance_x, 0.0));
    s.q.push_back(p.x.head<kNq>());
  }
  if (!r.landings.empty()) s.touchdown = r.landings.front().t;
  if (r.failure) s.failure = std::string(toString(r.failure->reason)) + ": " + r.failure->detail;
  return s;
}

struct Difference {
  double hip = 0.0, q = 0.0, step_time = 0.0;
};

Difference difference(const FirstStep& m, const FirstStep& r) {
  Difference d;
  const std::size_t n = std::min(m.t.size(), r.t.size());
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(m.t[i], r.t[i], 1e-9);  // the same sample clock (MuJoCo's is a sum of substeps)
    d.hip = std::max(d.hip, (m.hip[i] - r.hip[i]).norm());
    d.q = std::max(d.q, (m.q[i] - r.q[i]).cwiseAbs().maxCoeff());
  }
  d.step_time = std::abs(m.touchdown - r.touchdown);
  return d;
}

TEST(StiffContact, MujocoFirstStepConvergesToTheRigidPlantsAsTheContactStiffens) {
  const FirstStep rigid = firstStep(PlantKind::Rigid, {0.005, 0.0005});
  ASSERT_TRUE(rigid.failure.empty()) << rigid.failure;
  ASSERT_TRUE(std::isfinite(rigid.touchdown));
  ASSERT_GT(rigid.t.size(), 500u);  // a 0.72 s step
  const std::vector<Contact> settings{{0.02, 0.0005}, {0.01, 0.0005}, {0.005, 0.0005}, {0.002, 0.0005}, {0.001, 0.00025}};
  std::vector<Difference> d;
  for (const Contact& c : settings) {
    SCOPED_TRACE("solref time constant " + std::to_string(c.timeconst) + " s, timestep " + std::to_string(c.timestep));
    const FirstStep m = firstStep(PlantKind::Mujoco, c);
    ASSERT_TRUE(m.failure.empty()) << m.failure;
    ASSERT_TRUE(std::isfinite(m.touchdown));
    ASSERT_GT(m.t.size(), 500u);
    d.push_back(difference(m, rigid));
  }
  for (std::size_t i = 0; i < d.size(); ++i)
    std::printf("time constant %.3f s: hip %.3f mm, step time %.3f ms, joints %.2f mrad\n", settings[i].timeconst,
                1e3 * d[i].hip, 1e3 * d[i].step_time, 1e3 * d[i].q);
  for (std::size_t i = 1; i < d.size(); ++i) {
    SCOPED_TRACE("stiffening " + std::to_string(i));
    EXPECT_LT(d[i].hip, d[i - 1].hip);
    EXPECT_LE(d[i].step_time, d[i - 1].step_time);
    EXPECT_LT(d[i].q, d[i - 1].q);
  }
  // The figure at the stiffest setting (measured 0.15 mm, 0.53 ms, 1.5 mrad), and the softest far from it
  // (6.5 mm, 5.8 ms): the convergence is a factor of 40 in the hip path.
  EXPECT_LT(d.back().hip, 3e-4);
  EXPECT_LT(d.back().step_time, 1e-3);
  EXPECT_LT(d.back().q, 3e-3);
  EXPECT_GT(d.front().hip, 20.0 * d.back().hip);
  EXPECT_GT(d.front().step_time, 5.0 * d.back().step_time);
}

}  // namespace
