// Mass matrix and bias forces of walking::makeBiped against MuJoCo 2.2 on the MJCF of the same model file.
#include "../../common/data_root.hpp"
#include "rcbf/model/planar.hpp"
#include "rcbf/reference/mujoco/rabbit.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace {

using namespace rcbf;

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).cwiseAbs().maxCoeff() / std::max(1.0, ref.cwiseAbs().maxCoeff());
}

// 200 random states: hip anywhere in a 2 m box, angles in [-1.5, 1.5] rad, velocities in [-3, 3].
void compareWithMujoco(const walking::Options& options) {
  const walking::Description d = walking::loadModel(walking::defaultModelPath());
  const model::Planar p = walking::makeBiped(d, options);
  model::Workspace ws(p);
  reference::MujocoBiped mj(d, options);
  ASSERT_EQ(mj.nv(), 7);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-1.0, 1.0), ang(-1.5, 1.5), vel(-3.0, 3.0);
  double worst_M = 0.0, worst_h = 0.0;
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd q(7), v(7);
    q << pos(rng), pos(rng), ang(rng), ang(rng), ang(rng), ang(rng), ang(rng);
    for (int i = 0; i < 7; ++i) v[i] = vel(rng);
    mj.forward(q, v);
    worst_M = std::max(worst_M, relativeError(model::massMatrix(p, ws, q), mj.massMatrix()));
    worst_h = std::max(worst_h, relativeError(model::biasForces(p, ws, q, v), mj.biasForces()));
  }
  EXPECT_LE(worst_M, 1e-9);
  EXPECT_LE(worst_h, 1e-9);
  std::printf("load %.1f kg rotor %d: worst relative error M %.2e, h %.2e\n", options.load_mass,
              options.rotor_inertia, worst_M, worst_h);
}

TEST(PlanarVsMujoco, NoLoad) { compareWithMujoco({}); }

TEST(PlanarVsMujoco, FifteenKgTorsoLoad) {
  walking::Options o;
  o.load_mass = 15.0;
  compareWithMujoco(o);
}

TEST(PlanarVsMujoco, LoadAwayFromTheTorsoCom) {
  walking::Options o;
  o.load_mass = 15.0;
  o.load_position = 0.55;
  compareWithMujoco(o);
}

TEST(PlanarVsMujoco, RotorInertia) {
  walking::Options o;
  o.rotor_inertia = true;
  compareWithMujoco(o);
}

TEST(PlanarVsMujoco, MjcfHasNoCollidingGeomsAndMatchingGravity) {
  const walking::Description d = walking::loadModel(walking::defaultModelPath());
  reference::MujocoBiped mj(d);
  const std::string xml = reference::bipedMjcf(d);
  EXPECT_EQ(xml.find("<geom"), std::string::npos);
  EXPECT_NE(xml.find("contact=\"disable\""), std::string::npos);
  EXPECT_NE(xml.find("gravity=\"0 0 -9.81"), std::string::npos);
}

}  // namespace
