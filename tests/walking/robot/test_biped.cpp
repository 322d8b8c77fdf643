// The biped tree: geometry of the zero configuration, the torso load and the reflected rotor inertia; and
// makeBiped of models/rabbit.yaml is the five-link tree the model layer's tests build by hand.
#include "../../common/data_root.hpp"
#include "../../model/five_link_tree.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

namespace {

using namespace rcbf::model;
using namespace rcbf::walking;

Description rabbit() { return loadModel(defaultModelPath()); }

TEST(Biped, ZeroConfigurationGeometry) {
  const Planar p = makeBiped(rabbit());
  Workspace ws(p);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[0] = 0.3;  // hip at (0.3, 0.8)
  q[1] = 0.8;
  EXPECT_LE((pointPosition(p, ws, q, p.pointIndex(biped::kFoot1)) - Vec2(0.3, 0.0)).norm(), 1e-15);
  EXPECT_LE((pointPosition(p, ws, q, p.pointIndex(biped::kKnee2)) - Vec2(0.3, 0.4)).norm(), 1e-15);
  EXPECT_LE((pointPosition(p, ws, q, p.pointIndex(biped::kTorsoTop)) - Vec2(0.3, 1.43)).norm(), 1e-15);
  // COM height: (12*1.04 + 2*6.8*0.69 + 2*3.2*0.16) / 32.
  EXPECT_NEAR(centerOfMass(p, ws, q).y(), (12 * 1.04 + 2 * 6.8 * 0.69 + 2 * 3.2 * 0.16) / 32.0, 1e-15);
}

TEST(Biped, SignConventionPositiveAngleLeansForward) {
  const Planar p = makeBiped(rabbit());
  Workspace ws(p);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[2] = 0.1;  // torso pitch
  EXPECT_GT(pointPosition(p, ws, q, p.pointIndex(biped::kTorsoTop)).x(), 0.0);
  q.setZero();
  q[3] = 0.2;  // hip 1: the leg swings backwards (foot behind the hip)
  EXPECT_NEAR(pointPosition(p, ws, q, p.pointIndex(biped::kFoot1)).x(), -0.8 * std::sin(0.2), 1e-15);
}

TEST(Biped, TorsoLoadAddsMassAndMovesTheCom) {
  Options o;
  o.load_mass = 15.0;
  o.load_position = 0.5;
  const LinkParams t = loadedTorso(rabbit(), o);
  EXPECT_DOUBLE_EQ(t.mass, 27.0);
  EXPECT_NEAR(t.com, (12 * 0.24 + 15 * 0.5) / 27.0, 1e-15);
  EXPECT_NEAR(t.inertia, 1.33 + 12 * std::pow(0.24 - t.com, 2) + 15 * std::pow(0.5 - t.com, 2), 1e-14);
  EXPECT_DOUBLE_EQ(makeBiped(rabbit(), o).totalMass(), 47.0);
  // Default position: the torso COM, so the torso inertia is unchanged.
  Options at_com;
  at_com.load_mass = 15.0;
  EXPECT_DOUBLE_EQ(loadedTorso(rabbit(), at_com).inertia, 1.33);
  EXPECT_DOUBLE_EQ(loadedTorso(rabbit(), at_com).com, 0.24);
}

TEST(Biped, RotorInertiaOnTheFourLegJointDiagonals) {
  Options o;
  o.rotor_inertia = true;
  const Planar with = makeBiped(rabbit(), o), without = makeBiped(rabbit());
  Workspace w1(with), w2(without);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(7, -0.5, 0.7);
  const Eigen::MatrixXd dM = massMatrix(with, w1, q) - massMatrix(without, w2, q);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(7, 7);
  for (int j = 3; j < 7; ++j) expected(j, j) = 50.0 * 50.0 * 3.32e-4;
  EXPECT_LE((dM - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Biped, IsTheTreeOfTheModelTests) {
  namespace mt = rcbf::model::testing;
  for (const double load : {0.0, 15.0}) {
    for (const bool rotor : {false, true}) {
      Options o;
      o.load_mass = load;
      o.rotor_inertia = rotor;
      const Planar a = makeBiped(rabbit(), o), b = mt::fiveLinkTree({load, rotor});
      ASSERT_EQ(a.nq(), b.nq());
      Workspace wa(a), wb(b);
      for (int k = 0; k < 5; ++k) {
        const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(7, -0.5 + 0.1 * k, 0.7 - 0.2 * k);
        const Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(7, 1.0 - 0.3 * k, -0.8 + 0.1 * k);
        EXPECT_LE((massMatrix(a, wa, q) - massMatrix(b, wb, q)).cwiseAbs().maxCoeff(), 1e-12) << load << rotor;
        EXPECT_LE((biasForces(a, wa, q, v) - biasForces(b, wb, q, v)).cwiseAbs().maxCoeff(), 1e-12) << load << rotor;
        for (const char* point : {biped::kFoot1, biped::kFoot2, biped::kTorsoTop, biped::kKnee2})
          EXPECT_LE(
              (pointPosition(a, wa, q, a.pointIndex(point)) - pointPosition(b, wb, q, b.pointIndex(point))).norm(),
              1e-15);
      }
    }
  }
}

TEST(Biped, BadOptionsAreRejected) {
  Options o;
  o.load_mass = -1.0;
  EXPECT_THROW(makeBiped(rabbit(), o), std::invalid_argument);
  o.load_mass = 5.0;
  o.load_position = 0.7;  // beyond the 0.63 m torso
  EXPECT_THROW(makeBiped(rabbit(), o), std::invalid_argument);
}

}  // namespace
