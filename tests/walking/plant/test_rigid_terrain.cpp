// The rigid plant on stones at different heights (rigid_plant.hpp): the guard fires where the swing foot reaches the
// top of the stone under it (against the same flow sampled finely with no stone in reach), a foot driven into a
// stone's face is a stub (the event at the face), and a flat terrain leaves the plant as it was.
#include "../../common/data_root.hpp"
#include "rcbf/walking/plant/rigid_plant.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace rcbf::walking;

// A state with the swing foot about 0.3 m ahead of the stance foot, 2 cm up, moving forward and down at
// (0.4, -0.6) m/s (the joint rates: the least-norm solution of J dq = v), found on a grid of the swing leg's angles.
Vec10 approach(const Rabbit& r, double vx = 0.4, double vz = -0.6) {
  RabbitWorkspace ws(r);
  Vec10 best = Vec10::Zero();
  double err = 1e300;
  for (double q31 = -0.6; q31 <= 0.6; q31 += 0.05)
    for (double q32 = -1.2; q32 <= 1.2; q32 += 0.02)
      for (double q42 = 0.0; q42 <= 1.2; q42 += 0.02) {
      Vec10 x = Vec10::Zero();
      x[kQ31] = q31;
      x[kQ41] = 0.1;
      x[kQ1] = -0.05;
      x[kQ32] = q32;
      x[kQ42] = q42;
      const Vec2 p = swingFoot(r, ws, x).p;
      const double e = std::hypot(p.x() - 0.3, p.y() - 0.02);
      if (e < err) err = e, best = x;
    }
  const SwingFoot sf = swingFoot(r, ws, best);
  const Eigen::Matrix<double, 5, 1> dq = sf.J.transpose() * (sf.J * sf.J.transpose()).ldlt().solve(Vec2(vx, vz));
  best.tail<5>() = dq;
  return best;
}

Terrain twoStones(double target_center, double target_width, double target_top) {
  Terrain t;
  t.heights = true;
  t.floor = -2.0;
  t.stones = {{0.0, 0.05, 0.0}, {target_center, target_width, target_top}};
  return t;
}

PlantSetup setupOn(const Rabbit& r, const Terrain& t) {
  PlantSetup s;
  s.truth = &r;
  s.terrain = &t;
  return s;
}

TEST(RigidTerrain, TheGuardFiresAtTheStonesTop) {
  const Rabbit r = Rabbit::load(defaultModelPath());
  RabbitWorkspace ws(r);
  const Vec10 x0 = approach(r);
  const Vec2 p0 = swingFoot(r, ws, x0).p;
  ASSERT_NEAR(p0.y(), 0.02, 0.01);
  // A wide stone under the whole approach, its top 1 cm below the stance foot's.
  const Terrain stone = twoStones(p0.x(), 0.4, -0.01);
  RigidPlant plant(setupOn(r, stone));
  plant.reset(0.0, x0, 0.0);
  const PlantStep st = plant.advance(Vec4::Zero(), 0.5);
  ASSERT_TRUE(st.touchdown);
  EXPECT_FALSE(st.touchdown->stubbed);
  EXPECT_NEAR(st.touchdown->foot_z, -0.01, 1e-9);
  const double t_event = st.touchdown->t;
  // The reference: the same flow with the stone out of reach (the floor 2 m down), sampled every 10 us; the crossing
  // of z = -0.01 by linear interpolation between the samples around it.
  const Terrain far = twoStones(5.0, 0.05, -0.01);
  RigidPlant ref(setupOn(r, far));
  ref.reset(0.0, x0, 0.0);
  double t_prev = 0.0, z_prev = p0.y(), t_ref = -1.0;
  for (int k = 1; k <= 50000 && t_ref < 0; ++k) {
    const PlantStep s = ref.advance(Vec4::Zero(), 1e-5 * k);
    ASSERT_FALSE(s.touchdown);
    const double z = swingFoot(r, ws, ref.state()).p.y();
    if (z <= -0.01) t_ref = t_prev + (z_prev + 0.01) / (z_prev - z) * (s.t - t_prev);
    t_prev = s.t;
    z_prev = z;
  }
  ASSERT_GT(t_ref, 0.0);
  std::printf("guard at the stone's top: t = %.9f s, reference %.9f s, foot z %.3e m\n", t_event, t_ref,
              st.touchdown->foot_z);
  EXPECT_NEAR(t_event, t_ref, 1e-7);
  // On flat ground the guard is at z = 0, before the foot reaches the stone's top 1 cm lower.
  const Terrain flat = [] {
    Terrain t;
    t.stones = {{0.0, 0.05, 0.0}, {0.3, 0.4, 0.0}};
    return t;
  }();
  RigidPlant flat_plant(setupOn(r, flat));
  flat_plant.reset(0.0, x0, 0.0);
  const PlantStep fs = flat_plant.advance(Vec4::Zero(), 0.5);
  ASSERT_TRUE(fs.touchdown);
  EXPECT_LT(fs.touchdown->t, t_event);
  EXPECT_EQ(fs.touchdown->foot_z, 0.0);
  EXPECT_NEAR(swingFoot(r, ws, fs.touchdown->x_minus).p.y(), 0.0, 1e-9);
}

TEST(RigidTerrain, AFootDrivenIntoAFaceIsAStub) {
  const Rabbit r = Rabbit::load(defaultModelPath());
  RabbitWorkspace ws(r);
  const Vec10 x0 = approach(r, 0.8, -0.1);  // mostly forward
  const Vec2 p0 = swingFoot(r, ws, x0).p;
  // The stone's face 1 cm ahead of the foot, its top 10 cm above the foot.
  const double face = p0.x() + 0.01;
  const Terrain t = twoStones(face + 0.025, 0.05, 0.12);
  RigidPlant plant(setupOn(r, t));
  plant.reset(0.0, x0, 0.0);
  const PlantStep st = plant.advance(Vec4::Zero(), 0.5);
  ASSERT_TRUE(st.touchdown);
  EXPECT_TRUE(st.touchdown->stubbed);
  EXPECT_FALSE(st.touchdown->valid);
  EXPECT_EQ(st.status, PlantStep::Status::Stopped);
  std::printf("stub: foot at x = %.9f m (face %.9f m), z = %.4f m (top 0.12 m)\n", st.touchdown->foot_x, face,
              st.touchdown->foot_z);
  EXPECT_NEAR(st.touchdown->foot_x, face, 1e-6);
  EXPECT_LT(st.touchdown->foot_z, 0.12 - 0.05);
  EXPECT_NEAR(st.touchdown->margin, st.touchdown->foot_z - 0.12, 1e-15);
}

}  // namespace
