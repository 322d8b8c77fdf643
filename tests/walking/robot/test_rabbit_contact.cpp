// RABBIT impact map, leg relabelling, guard and stance-foot ground reaction.
#include "../../common/data_root.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace rcbf;
using namespace rcbf::walking;

Rabbit rabbit(double load = 0.0, bool rotor = false) {
  walking::Options o;
  o.load_mass = load;
  o.rotor_inertia = rotor;
  return Rabbit::load(walking::defaultModelPath(), o);
}

// A pre-impact-like state: legs about symmetric about the hip (the stance leg pointing back by about a, the swing
// leg forward), random knee bends and torso angle, so the swing foot is near but not exactly on the ground (the
// map does not need it there), and velocities of a forward step.
Vec10 preImpact(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double a = 0.25 + 0.05 * u(rng);
  Vec10 x;
  x << a + 0.05 * u(rng), -a + 0.05 * u(rng), 0.1 * (1 + u(rng)), 0.1 * (1 + u(rng)), 0.1 * u(rng),
      // velocities: stance leg rotating forward, swing leg swinging forward
      1.0 + 0.3 * u(rng), -0.5 + 0.3 * u(rng), 0.5 * u(rng), 0.5 * u(rng), 0.3 * u(rng);
  // Torso angle q1 shifts every absolute angle: keep the stance leg's absolute angle q1 + q31 at about a.
  x[kQ31] -= x[kQ1];
  x[kQ32] -= x[kQ1];
  return x;
}

TEST(RabbitImpact, NewStanceFootStopsAndAngularMomentumIsConserved) {
  for (double load : {0.0, 15.0})
    for (bool rotor : {false, true}) {
      const Rabbit r = rabbit(load, rotor);
      RabbitWorkspace ws(r);
      std::mt19937 rng(3);
      double worst_v = 0, worst_k = 0;
      for (int k = 0; k < 200; ++k) {
        const Vec10 xm = preImpact(rng);
        const ImpactResult res = impactMap(r, ws, xm);
        const Vec5 q = xm.head<5>();
        const Vec7 qe = extendedCoordinates(r, ws, q);
        const Vec7 dqe_minus = extendedVelocity(r, ws, q, xm.tail<5>());
        // New stance foot (the old swing foot) at rest after the map.
        const Vec2 v_new = extendedFootJacobian(r, ws, qe, true) * res.dqe_plus;
        worst_v = std::max(worst_v, v_new.norm());
        // Angular momentum about the impact point: the impulse passes through it.
        const model::Vec2 impact_point = extendedFootPosition(r, ws, qe, true);
        const double k_minus = model::angularMomentum(r.floating(), ws.floating, toFloatingOrder(qe),
                                                      toFloatingOrder(dqe_minus), impact_point);
        const double k_plus = model::angularMomentum(r.floating(), ws.floating, toFloatingOrder(qe),
                                                     toFloatingOrder(res.dqe_plus), impact_point);
        worst_k = std::max(worst_k, std::abs(k_plus - k_minus) / std::max(1.0, std::abs(k_minus)));
        // Linear momentum changes by exactly the impulse.
        const model::Vec2 p_minus = model::linearMomentum(r.floating(), ws.floating, toFloatingOrder(qe),
                                                          toFloatingOrder(dqe_minus));
        const model::Vec2 p_plus = model::linearMomentum(r.floating(), ws.floating, toFloatingOrder(qe),
                                                         toFloatingOrder(res.dqe_plus));
        EXPECT_LE((p_plus - p_minus - res.impulse).norm(), 1e-10 * std::max(1.0, p_minus.norm()));
        // The relabelled post-impact state is a pinned motion about the new stance foot: its hip velocity
        // from the pinned model equals the extended model's.
        const Vec7 dqe_check = extendedVelocity(r, ws, res.x_plus.head<5>(), res.x_plus.tail<5>());
        EXPECT_LE((dqe_check.tail<2>() - res.dqe_plus.tail<2>()).norm(), 1e-10);
        EXPECT_EQ(res.x_plus.head<5>(), relabel(q));
      }
      EXPECT_LE(worst_v, 1e-12) << "load " << load << " rotor " << rotor;
      EXPECT_LE(worst_k, 1e-10) << "load " << load << " rotor " << rotor;
    }
}

TEST(RabbitImpact, RelabellingIsAnInvolution) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec5 q;
  for (int i = 0; i < 5; ++i) q[i] = u(rng);
  EXPECT_EQ(relabel(relabel(q)), q);
  EXPECT_EQ(relabelMatrix() * q, relabel(q));
  EXPECT_EQ(relabelMatrix() * relabelMatrix(), Mat5::Identity());
  EXPECT_EQ(relabel(q)[kQ31], q[kQ32]);
  EXPECT_EQ(relabel(q)[kQ42], q[kQ41]);
  EXPECT_EQ(relabel(q)[kQ1], q[kQ1]);
}

// A symmetric double-support posture hit with the swing foot moving down and forward: a valid impact whose
// impulse pushes up; the same posture with the swing foot moving up is a pulling impulse, reported invalid.
TEST(RabbitImpact, ValidityChecks) {
  const Rabbit r = rabbit();
  RabbitWorkspace ws(r);
  Vec10 x = Vec10::Zero();
  x[kQ31] = 0.25;
  x[kQ32] = -0.25;
  // Stance leg rotating forward (hip moving forward and down), swing leg swinging forward more slowly, so the
  // swing foot moves forward and down.
  x.tail<5>() << 1.2, -0.6, 0.0, 0.0, 0.0;
  ASSERT_NEAR(swingFootHeight(r, ws, x.head<5>()), 0.0, 1e-15);
  const ImpactResult good = impactMap(r, ws, x);
  EXPECT_GT(good.impulse[1], 0.0);
  EXPECT_NEAR(good.step_length, 2 * 0.8 * std::sin(0.25), 1e-12);
  EXPECT_EQ(good.valid, good.friction_ok && good.liftoff_ok);
  EXPECT_TRUE(good.valid) << good.reason;
  EXPECT_TRUE(good.reason.empty());
  Vec10 up = x;
  up.tail<5>() *= -1.0;  // everything reversed: the swing foot moves up and back
  const ImpactResult bad = impactMap(r, ws, up);
  EXPECT_LT(bad.impulse[1], 0.0);
  EXPECT_FALSE(bad.friction_ok);
  EXPECT_FALSE(bad.valid);
  EXPECT_NE(bad.reason.find("N = "), std::string::npos) << bad.reason;
  // A tight friction coefficient rejects the good impact's impulse if it has any tangential part.
  ImpactSettings tight;
  tight.friction = 0.5 * std::abs(good.impulse[0] / good.impulse[1]);
  EXPECT_FALSE(impactMap(r, ws, x, tight).friction_ok);
}

TEST(RabbitGuard, HeightDescendingAndAhead) {
  const Rabbit r = rabbit();
  RabbitWorkspace ws(r);
  Vec10 x = Vec10::Zero();
  x[kQ31] = 0.25;
  x[kQ32] = -0.25;
  x.tail<5>() << 1.2, -0.6, 0.0, 0.0, 0.0;
  EXPECT_TRUE(guardArmed(r, ws, x));
  GuardSettings far;
  far.min_step = 0.5;  // the step is 0.396 m
  EXPECT_FALSE(guardArmed(r, ws, x, far));
  Vec10 rising = x;
  rising.tail<5>() *= -1.0;
  EXPECT_FALSE(guardArmed(r, ws, rising));
  Vec10 behind = x;  // mirrored posture: swing foot behind the stance foot (just after lift-off)
  behind[kQ31] = -0.25;
  behind[kQ32] = 0.25;
  behind.tail<5>() << 1.2, -0.6, 0.0, 0.0, 0.0;
  EXPECT_FALSE(guardArmed(r, ws, behind));
  // From the zero configuration, bending the swing knee lifts the swing foot by 0.4 (1 - cos 0.3).
  Vec5 q = Vec5::Zero();
  q[kQ42] = 0.3;
  EXPECT_NEAR(swingFootHeight(r, ws, q), 0.4 * (1 - std::cos(0.3)), 1e-15);
}

// lambda from the pinned model: ddq from D ddq + H = B u, extended to ddqe with the stance foot held, then the
// hip rows of the extended equations De ddqe + He = Be u + E' lambda give lambda (E's hip columns are I).
Vec2 pinnedMultiplier(const Rabbit& r, RabbitWorkspace& ws, const Vec10& x, const Vec4& u) {
  const Vec5 q = x.head<5>(), dq = x.tail<5>();
  const Vec5 ddq = acceleration(r, ws, x, u);
  const Vec7 qe = extendedCoordinates(r, ws, q);
  const Vec7 dqe = extendedVelocity(r, ws, q, dq);
  const Mat27 E = extendedFootJacobian(r, ws, qe, false);
  const Vec2 Ed = extendedFootJdotQdot(r, ws, qe, dqe, false);
  Vec7 ddqe;
  ddqe.head<5>() = ddq;
  ddqe.tail<2>() = -(E.leftCols<5>() * ddq + Ed);  // E ddqe + E' dqe = 0
  extendedDynamics(r, ws, qe, dqe);
  const Vec7 residual = ws.De * ddqe + ws.He - extendedInputMatrix() * u;
  return residual.tail<2>();
}

TEST(RabbitGroundReaction, ExtendedModelEqualsPinnedMultiplierAndNewton) {
  for (double load : {0.0, 15.0})
    for (bool rotor : {false, true}) {
      const Rabbit r = rabbit(load, rotor);
      RabbitWorkspace ws(r);
      std::mt19937 rng(9);
      std::uniform_real_distribution<double> U(-1.0, 1.0);
      double worst = 0, worst_newton = 0;
      for (int k = 0; k < 200; ++k) {
        Vec10 x;
        for (int i = 0; i < 10; ++i) x[i] = (i < 5 ? 1.0 : 2.0) * U(rng);
        Vec4 u;
        for (int i = 0; i < 4; ++i) u[i] = 150.0 * U(rng);
        const Vec2 lambda = groundReactionForce(r, ws, x, u);
        const Vec2 ref = pinnedMultiplier(r, ws, x, u);
        worst = std::max(worst, (lambda - ref).norm() / std::max(1.0, ref.norm()));
        // Newton for the whole robot: lambda + m g = m a_com, a_com from the pinned tree's RNEA root force.
        const Vec5 ddq = acceleration(r, ws, x, u);
        Eigen::Matrix<double, 5, 1> th, dth, ddth;
        th << x[kQ1] + x[kQ31] + x[kQ41], -x[kQ41], -x[kQ31], x[kQ32], x[kQ42];
        dth << x[5 + kQ1] + x[5 + kQ31] + x[5 + kQ41], -x[5 + kQ41], -x[5 + kQ31], x[5 + kQ32], x[5 + kQ42];
        ddth << ddq[kQ1] + ddq[kQ31] + ddq[kQ41], -ddq[kQ41], -ddq[kQ31], ddq[kQ32], ddq[kQ42];
        model::rnea(r.pinned(), ws.pinned, th, dth, ddth);
        worst_newton = std::max(worst_newton, (lambda - ws.pinned.force[0]).norm() / std::max(1.0, ref.norm()));
        // Affine form against the direct computation for this u.
        const GroundReaction g = groundReaction(r, ws, x);
        EXPECT_LE((g(u) - ref).norm(), 1e-9 * std::max(1.0, ref.norm()));
      }
      EXPECT_LE(worst, 1e-9) << "load " << load << " rotor " << rotor;
      EXPECT_LE(worst_newton, 1e-9) << "load " << load << " rotor " << rotor;
    }
}

TEST(RabbitGroundReaction, StandingStillCarriesTheWeight) {
  const Rabbit r = rabbit(15.0);
  RabbitWorkspace ws(r);
  // Upright and at rest, with the torques that hold every joint (gravity compensation of the actuated rows):
  // the stance foot carries the whole weight with no tangential force.
  const Vec10 x = Vec10::Zero();
  const Vec2 lambda = groundReactionForce(r, ws, x, Vec4::Zero());
  EXPECT_NEAR(lambda[1], 47.0 * 9.81, 1e-9);
  EXPECT_NEAR(lambda[0], 0.0, 1e-9);
}

}  // namespace

// The controller's state of a compliant contact's motion (pinnedProjection): a floating motion whose stance foot
// moves (random: the impact's skid, a vibration) is mapped to the pinned motion nearest in the kinetic-energy
// metric. Invariants checked: the result is a pinned motion (its hip velocity from the pinned model equals the
// projected floating velocity, so the stance foot is at rest), the angular momentum about the stance foot is
// unchanged (a plastic impulse there), the linear momentum changes by an impulse at the foot only, and a pinned
// motion passes bit for bit.
TEST(RabbitPinnedProjection, StopsTheStanceFootAndKeepsTheAngularMomentumAboutIt) {
  for (double load : {0.0, 15.0}) {
    const Rabbit r = rabbit(load);
    RabbitWorkspace ws(r);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst_hip = 0, worst_k = 0, moved = 0;
    for (int k = 0; k < 200; ++k) {
      const Vec10 x = preImpact(rng);
      const Vec5 q = x.head<5>();
      const Vec7 qe = extendedCoordinates(r, ws, q);
      // A floating motion: the pinned one plus a random stance foot velocity (up to 3 m/s, the landing skid).
      Vec7 dqe = extendedVelocity(r, ws, q, x.tail<5>());
      const Vec2 v_foot(3.0 * u(rng), 0.5 * u(rng));
      dqe.tail<2>() += v_foot;  // moving the hip with fixed angles moves the stance foot by the same velocity
      ASSERT_LE((extendedFootJacobian(r, ws, qe, false) * dqe - v_foot).norm(), 1e-12);
      const Vec10 xp = pinnedProjection(r, ws, x, v_foot);
      EXPECT_EQ(xp.head<5>(), q);
      moved = std::max(moved, (xp.tail<5>() - x.tail<5>()).norm());
      // The projected floating velocity: the pinned motion's, with its hip velocity from the pinned model.
      const Vec7 dqe_plus = extendedVelocity(r, ws, q, xp.tail<5>());
      EXPECT_LE((extendedFootJacobian(r, ws, qe, false) * dqe_plus).norm(), 1e-12);
      // The momentum change is an impulse at the stance foot: De (dqe+ - dqe) = E' lambda for some lambda.
      extendedDynamics(r, ws, qe, Vec7::Zero());
      const Vec7 dp = ws.De * (dqe_plus - dqe);
      const Mat27 E = extendedFootJacobian(r, ws, qe, false);
      const Vec2 lambda = (E * E.transpose()).ldlt().solve(E * dp);
      worst_hip = std::max(worst_hip, (dp - E.transpose() * lambda).norm() / std::max(1.0, dp.norm()));
      const model::Vec2 foot = extendedFootPosition(r, ws, qe, false);
      const double k_minus =
          model::angularMomentum(r.floating(), ws.floating, toFloatingOrder(qe), toFloatingOrder(dqe), foot);
      const double k_plus =
          model::angularMomentum(r.floating(), ws.floating, toFloatingOrder(qe), toFloatingOrder(dqe_plus), foot);
      worst_k = std::max(worst_k, std::abs(k_plus - k_minus) / std::max(1.0, std::abs(k_minus)));
      // Pinned motions pass unchanged, bit for bit.
      EXPECT_EQ(pinnedProjection(r, ws, x, Vec2::Zero()), x);
    }
    EXPECT_LE(worst_hip, 1e-10) << "load " << load;
    EXPECT_LE(worst_k, 1e-10) << "load " << load;
    EXPECT_GT(moved, 0.5) << "a 3 m/s foot velocity changes the joint rates";
  }
}

// The same projection is the impact map seen from the new stance leg: relabel the pre-impact state (the landing
// foot becomes leg 1, moving at the swing foot's pre-impact velocity) and project: equals impactMap's x+.
TEST(RabbitPinnedProjection, IsTheImpactMapFromTheLandingLeg) {
  const Rabbit r = rabbit(10.0);
  RabbitWorkspace ws(r);
  std::mt19937 rng(7);
  for (int k = 0; k < 100; ++k) {
    const Vec10 xm = preImpact(rng);
    const ImpactResult res = impactMap(r, ws, xm);
    const Vec7 qe = extendedCoordinates(r, ws, xm.head<5>());
    const Vec2 v_swing = extendedFootJacobian(r, ws, qe, true) * extendedVelocity(r, ws, xm.head<5>(), xm.tail<5>());
    Vec10 xr;
    xr << relabel(Vec5(xm.head<5>())), relabel(Vec5(xm.tail<5>()));
    const Vec10 xp = pinnedProjection(r, ws, xr, v_swing);
    EXPECT_LE((xp - res.x_plus).norm(), 1e-10 * std::max(1.0, res.x_plus.norm())) << k;
  }
}
