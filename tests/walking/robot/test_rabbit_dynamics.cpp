// RABBIT stance dynamics: the pinned tree (direct) against the projection of the 7-DOF floating model, energy
// balance, swing-foot kinematics against finite differences, and the coordinate conventions.
#include "../../common/data_root.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace rcbf;
using namespace rcbf::walking;

struct Random {
  std::mt19937 rng{5};
  template <int N>
  Eigen::Matrix<double, N, 1> vec(double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Eigen::Matrix<double, N, 1> x;
    for (int i = 0; i < N; ++i) x[i] = u(rng);
    return x;
  }
  Vec10 state() {
    Vec10 x;
    x << vec<5>(1.0), vec<5>(2.0);
    return x;
  }
};

Rabbit rabbit(double load = 0.0, bool rotor = false) {
  walking::Options o;
  o.load_mass = load;
  o.rotor_inertia = rotor;
  return Rabbit::load(walking::defaultModelPath(), o);
}

// Projection of the extended model onto the pinned stance: qe = [q; p_hip(q)], dqe = Jh dq,
// ddqe = Jh ddq + Jh' dq with Jh = [I5; J_hip], so D = Jh' De Jh and H = Jh' (De [0; J_hip' dq] + He).
void projected(const Rabbit& r, RabbitWorkspace& ws, const Vec5& q, const Vec5& dq, Mat5& D, Vec5& H) {
  const Vec7 qe = extendedCoordinates(r, ws, q);
  const Vec7 dqe = extendedVelocity(r, ws, q, dq);
  // Hip relative to the stance foot: p_hip = p_foot1 - (p_foot1 - p_hip), differentiated in the extended model.
  const Mat27 Ef = extendedFootJacobian(r, ws, qe, false);
  const Vec2 Efd = extendedFootJdotQdot(r, ws, qe, dqe, false);
  // The stance foot is fixed: Ef dqe = 0 and Ef ddqe + Efd = 0; the hip columns of Ef are the identity.
  Eigen::Matrix<double, 7, 5> Jh = Eigen::Matrix<double, 7, 5>::Zero();
  Jh.topRows<5>().setIdentity();
  Jh.bottomRows<2>() = -Ef.leftCols<5>();
  Vec7 drift = Vec7::Zero();
  drift.tail<2>() = -Efd;
  extendedDynamics(r, ws, qe, dqe);
  D = Jh.transpose() * ws.De * Jh;
  H = Jh.transpose() * (ws.De * drift + ws.He);
}

TEST(RabbitDynamics, PinnedTreeEqualsProjectedExtendedModel) {
  for (double load : {0.0, 15.0})
    for (bool rotor : {false, true}) {
      const Rabbit r = rabbit(load, rotor);
      RabbitWorkspace ws(r);
      Random rnd;
      double worst_D = 0, worst_H = 0;
      for (int k = 0; k < 200; ++k) {
        const Vec10 x = rnd.state();
        Mat5 D;
        Vec5 H;
        projected(r, ws, x.head<5>(), x.tail<5>(), D, H);
        pinnedDynamics(r, ws, x.head<5>(), x.tail<5>());
        worst_D = std::max(worst_D, (ws.D - D).cwiseAbs().maxCoeff() / D.cwiseAbs().maxCoeff());
        worst_H = std::max(worst_H, (ws.H - H).cwiseAbs().maxCoeff() / std::max(1.0, H.cwiseAbs().maxCoeff()));
      }
      EXPECT_LE(worst_D, 1e-12) << "load " << load << " rotor " << rotor;
      EXPECT_LE(worst_H, 1e-12) << "load " << load << " rotor " << rotor;
    }
}

TEST(RabbitDynamics, StanceMassMatrixSymmetricPositiveDefinite) {
  const Rabbit r = rabbit();
  RabbitWorkspace ws(r);
  Random rnd;
  for (int k = 0; k < 100; ++k) {
    const Vec10 x = rnd.state();
    pinnedDynamics(r, ws, x.head<5>(), x.tail<5>());
    EXPECT_LE((ws.D - ws.D.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat5>(ws.D).eigenvalues().minCoeff(), 0.0);
  }
}

// dE/dt = dq' B u pointwise along ddq = D^-1 (B u - H) (equivalently D' - 2C is skew-symmetric).
TEST(RabbitDynamics, EnergyRateEqualsPowerOfTheTorques) {
  for (bool rotor : {false, true}) {
    const Rabbit r = rabbit(10.0, rotor);
    RabbitWorkspace ws(r);
    Random rnd;
    for (int k = 0; k < 100; ++k) {
      const Vec10 x = rnd.state();
      const Vec4 u = rnd.vec<4>(150.0);
      const Vec5 ddq = acceleration(r, ws, x, u);
      Vec10 xdot;
      xdot << x.tail<5>(), ddq;
      const double e = 1e-5;
      const double dEdt = (totalEnergy(r, ws, x + e * xdot) - totalEnergy(r, ws, x - e * xdot)) / (2 * e);
      const double power = x.tail<5>().dot(inputMatrix() * u);
      EXPECT_NEAR(dEdt, power, 1e-6 * std::max(1.0, std::abs(power)));
      // Kinetic energy from link velocities equals 1/2 dq' D dq.
      pinnedDynamics(r, ws, x.head<5>(), x.tail<5>());
      const double T = 0.5 * x.tail<5>().dot(ws.D * x.tail<5>());
      EXPECT_NEAR(kineticEnergy(r, ws, x), T, 1e-12 * std::max(1.0, T));
    }
  }
}

// The dynamics cache of a workspace (pinnedDynamics skips a repeated state): one workspace that goes from state to
// state, back to an earlier one and to another model gives what a fresh workspace gives, bit for bit (D, H, the
// acceleration and its factor).
TEST(RabbitDynamics, RepeatedStatesAndModelsOnOneWorkspaceEqualFreshWorkspaces) {
  const Rabbit a = rabbit(), b = rabbit(15.0);
  RabbitWorkspace shared(a);
  Random rnd;
  const Vec10 x1 = rnd.state(), x2 = rnd.state();
  const Vec4 u = rnd.vec<4>(100.0);
  struct Visit {
    const Rabbit* model;
    Vec10 x;
  };
  for (const Visit& v : {Visit{&a, x1}, Visit{&a, x1}, Visit{&a, x2}, Visit{&b, x2}, Visit{&a, x1}, Visit{&b, x1},
                         Visit{&b, x1}}) {
    const Vec5 ddq = acceleration(*v.model, shared, v.x, u);
    RabbitWorkspace fresh(*v.model);
    const Vec5 ref = acceleration(*v.model, fresh, v.x, u);
    EXPECT_EQ(shared.D, fresh.D);
    EXPECT_EQ(shared.H, fresh.H);
    EXPECT_EQ(ddq, ref);
    EXPECT_EQ(pinnedFactor(shared).L, pinnedFactor(fresh).L);
  }
  // A repeated state with another torque: the cached factor, the new torque's acceleration.
  const Vec5 again = acceleration(a, shared, x1, Vec4(-u));
  RabbitWorkspace fresh(a);
  EXPECT_EQ(again, acceleration(a, fresh, x1, Vec4(-u)));
  EXPECT_NE(again, acceleration(a, fresh, x1, u));
}

// The unrolled 5 x 5 Cholesky against Eigen's LLT on random SPD matrices (condition numbers up to ~1e4, as D's):
// the factor and both solves agree to round-off; L L' = A.
TEST(Cholesky5, EqualsEigensLltOnRandomSpdMatrices) {
  Random rnd;
  double worst_l = 0.0, worst_x = 0.0, worst_a = 0.0;
  for (int k = 0; k < 500; ++k) {
    Mat5 R;
    for (int c = 0; c < 5; ++c) R.col(c) = rnd.vec<5>(1.0);
    const Mat5 A = R * R.transpose() + (1e-4 + 0.01 * (k % 7)) * Mat5::Identity();
    Cholesky5 c;
    c.compute(A);
    const Eigen::LLT<Mat5> ref(A);
    const Mat5 L = c.L.triangularView<Eigen::Lower>();
    worst_l = std::max(worst_l, (L - Mat5(ref.matrixL())).cwiseAbs().maxCoeff() / A.cwiseAbs().maxCoeff());
    worst_a = std::max(worst_a, (L * L.transpose() - A).cwiseAbs().maxCoeff() / A.cwiseAbs().maxCoeff());
    const Vec5 b = rnd.vec<5>(1.0);
    const Mat54 B = inputMatrix();
    const Vec5 xr = ref.solve(b);
    const Mat54 Xr = ref.solve(B);
    worst_x = std::max({worst_x, (c.solve(b) - xr).norm() / xr.norm(), (c.solve(B) - Xr).norm() / Xr.norm()});
  }
  EXPECT_LE(worst_l, 1e-12);
  EXPECT_LE(worst_a, 1e-13);
  EXPECT_LE(worst_x, 1e-9);  // the solves carry the condition number
}

TEST(RabbitDynamics, VectorFieldsMatchAcceleration) {
  const Rabbit r = rabbit();
  RabbitWorkspace ws(r);
  Random rnd;
  const Vec10 x = rnd.state();
  const Vec4 u = rnd.vec<4>(100.0);
  Vec10 f;
  Mat10x4 g;
  stanceVectorFields(r, ws, x, f, g);
  const Vec10 xdot = f + g * u;
  EXPECT_LE((xdot.head<5>() - x.tail<5>()).norm(), 0.0);
  EXPECT_LE((xdot.tail<5>() - acceleration(r, ws, x, u)).norm(), 1e-10);
}

TEST(RabbitDynamics, SwingFootJacobianAndJdotDqMatchFiniteDifferences) {
  const Rabbit r = rabbit();
  RabbitWorkspace ws(r);
  Random rnd;
  const double e = std::sqrt(std::numeric_limits<double>::epsilon());
  for (int k = 0; k < 50; ++k) {
    const Vec10 x = rnd.state();
    const SwingFoot s = swingFoot(r, ws, x);
    for (int j = 0; j < 5; ++j) {
      Vec10 xp = x, xm = x;
      xp[j] += e;
      xm[j] -= e;
      const Vec2 fd = (swingFoot(r, ws, xp).p - swingFoot(r, ws, xm).p) / (2 * e);
      EXPECT_LE((fd - s.J.col(j)).norm(), 1e-7);
    }
    // J' dq = d/dt (J) dq along q' = dq, dq held.
    Vec10 xp = x, xm = x;
    xp.head<5>() += e * x.tail<5>();
    xm.head<5>() -= e * x.tail<5>();
    const Vec2 fd = (swingFoot(r, ws, xp).J - swingFoot(r, ws, xm).J) * x.tail<5>() / (2 * e);
    EXPECT_LE((fd - s.Jdot_dq).norm(), 1e-6 * std::max(1.0, s.Jdot_dq.norm()));
    EXPECT_LE((s.v - s.J * x.tail<5>()).norm(), 1e-15);
    EXPECT_NEAR(swingFootHeight(r, ws, x.head<5>()), s.p.y(), 1e-15);
  }
}

TEST(RabbitDynamics, ZeroConfigurationAndSigns) {
  const Rabbit r = rabbit();
  RabbitWorkspace ws(r);
  EXPECT_DOUBLE_EQ(r.totalMass(), 32.0);
  const Points p0 = points(r, ws, Vec5::Zero());
  EXPECT_LE((p0.hip - Vec2(0.0, 0.8)).norm(), 1e-15);
  EXPECT_LE((p0.torso_top - Vec2(0.0, 1.43)).norm(), 1e-15);
  EXPECT_LE(p0.swing_foot.norm(), 1e-15);
  // Stance leg straight, pointing backwards by 0.2 rad (q31 = 0.2): the hip is ahead of the stance foot.
  Vec5 q = Vec5::Zero();
  q[kQ31] = 0.2;
  q[kQ1] = 0.0;
  const Points p = points(r, ws, q);
  EXPECT_NEAR(p.hip.x(), 0.8 * std::sin(0.2), 1e-15);
  EXPECT_NEAR(p.hip.y(), 0.8 * std::cos(0.2), 1e-15);
  // Knee bend q41 > 0 folds the stance tibia backwards relative to the femur: knee ahead of the foot-hip line.
  q.setZero();
  q[kQ41] = 0.4;
  q[kQ31] = -0.2;
  const Points b = points(r, ws, q);
  EXPECT_GT(b.stance_knee.x(), 0.5 * b.hip.x());
  // The pinned model agrees with the floating one on every point.
  const Vec7 qe = extendedCoordinates(r, ws, q, Vec2(1.0, 0.0));
  EXPECT_LE((extendedFootPosition(r, ws, qe, false) - Vec2(1.0, 0.0)).norm(), 1e-15);
  EXPECT_LE((extendedFootPosition(r, ws, qe, true) - b.swing_foot - Vec2(1.0, 0.0)).norm(), 1e-15);
}

TEST(RabbitDynamics, FloatingOrderRoundTrips) {
  Random rnd;
  const Vec7 qe = rnd.vec<7>(1.0);
  EXPECT_EQ(fromFloatingOrder(toFloatingOrder(qe)), qe);
  const Vec7 p = toFloatingOrder(qe);
  EXPECT_EQ(p[0], qe[5]);
  EXPECT_EQ(p[2], qe[kQ1]);
  EXPECT_EQ(p[3], qe[kQ31]);
}

}  // namespace
