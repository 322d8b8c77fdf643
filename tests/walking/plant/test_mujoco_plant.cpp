// The MuJoCo plant (mujoco_plant.hpp): the coordinate maps are inverse to each other, a gravity-compensated robot
// stands still, a dropped robot's contact impulse is its momentum change and its weight at rest, the touch-down
// rule, and the `plant:` section's errors.
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/plant/mujoco_plant.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <random>

namespace {

using namespace rcbf;
using namespace rcbf::walking;

const Rabbit& rabbit() {
  static const Rabbit r = Rabbit::load(walking::defaultModelPath());
  return r;
}

// Controller -> MuJoCo -> controller: reset() then measure() gives x and the stance foot back, and MuJoCo's stance
// foot is at rest (our pinned kinematics agree with MuJoCo's).
TEST(MujocoPlant, ControllerToMujocoToControllerIsTheIdentity) {
  MujocoPlant plant(rabbit());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-0.8, 0.8), rate(-3.0, 3.0), pos(-2.0, 2.0);
  double worst_x = 0.0, worst_foot = 0.0, worst_foot_v = 0.0;
  for (int k = 0; k < 200; ++k) {
    Vec10 x;
    for (int i = 0; i < 5; ++i) x[i] = ang(rng), x[5 + i] = rate(rng);
    const int stance = 1 + k % 2;
    const Vec2 foot(pos(rng), 0.1 * pos(rng));
    plant.reset(x, stance, foot, 0.25);
    const PlantMeasurement& m = plant.measure();
    EXPECT_EQ(m.stance, stance);
    EXPECT_EQ(m.time, 0.25);
    worst_x = std::max(worst_x, (m.x - x).cwiseAbs().maxCoeff());
    worst_foot = std::max(worst_foot, (m.stance_foot - foot).cwiseAbs().maxCoeff());
    worst_foot_v = std::max(worst_foot_v, m.stance_foot_velocity.cwiseAbs().maxCoeff());
  }
  std::printf("controller -> MuJoCo -> controller: x %.2e, stance foot %.2e m, its velocity %.2e m/s\n", worst_x,
              worst_foot, worst_foot_v);
  EXPECT_LE(worst_x, 1e-12);
  EXPECT_LE(worst_foot, 1e-12);
  EXPECT_LE(worst_foot_v, 1e-12);
}

// MuJoCo -> controller -> MuJoCo, for MuJoCo states with the stance foot at rest (what the 12 controller numbers
// can describe): measure() then reset() gives qpos and qvel back. The rest state is made with MuJoCo's own foot
// velocity (the slides move every point alike), not with our kinematics.
TEST(MujocoPlant, MujocoToControllerToMujocoIsTheIdentity) {
  MujocoPlant plant(rabbit());
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> ang(-0.8, 0.8), rate(-3.0, 3.0), pos(-2.0, 2.0);
  double worst_q = 0.0, worst_v = 0.0;
  for (int k = 0; k < 200; ++k) {
    const int stance = 1 + k % 2;
    Vec7 q, v;
    q << pos(rng), 0.8 + 0.1 * pos(rng), ang(rng), ang(rng), ang(rng), ang(rng), ang(rng);
    v << 0.0, 0.0, rate(rng), rate(rng), rate(rng), rate(rng), rate(rng);
    plant.setState(q, v, stance);
    v.head<2>() = -plant.measure().feet[stance - 1].velocity;
    plant.setState(q, v, stance);
    ASSERT_LE(plant.measure().stance_foot_velocity.norm(), 1e-12);
    const PlantMeasurement m = plant.measure();
    plant.reset(m.x, m.stance, m.stance_foot);
    worst_q = std::max(worst_q, (plant.qFloating() - q).cwiseAbs().maxCoeff());
    worst_v = std::max(worst_v, (plant.vFloating() - v).cwiseAbs().maxCoeff());
  }
  std::printf("MuJoCo -> controller -> MuJoCo: qpos %.2e, qvel %.2e\n", worst_q, worst_v);
  EXPECT_LE(worst_q, 1e-12);
  EXPECT_LE(worst_v, 1e-12);
}

// The symmetric double-support posture: torso upright, femurs at +-phi, both tibias vertical (so the spheres touch
// the ground below the model's foot points), stance foot (leg 1, behind the hip) at the origin.
Vec10 doubleSupport(double phi) {
  Vec10 x = Vec10::Zero();
  x[kQ31] = phi;
  x[kQ41] = -phi;
  x[kQ32] = -phi;
  x[kQ42] = phi;
  return x;
}

// Gravity compensation of a double-support posture from our extended model: G = Be u + E1' N1 e_z + E2' N2 e_z
// (normal forces only, no tangential ones, so friction is not needed), least squares; the residual is asserted.
struct Statics {
  Vec4 u;
  double N1, N2;
};
Statics doubleSupportStatics(const Vec10& x) {
  RabbitWorkspace ws(rabbit());
  const Vec7 qe = extendedCoordinates(rabbit(), ws, x.head<5>());
  extendedDynamics(rabbit(), ws, qe, Vec7::Zero());
  Eigen::Matrix<double, 7, 6> A;
  A.leftCols<4>() = extendedInputMatrix();
  A.col(4) = extendedFootJacobian(rabbit(), ws, qe, false).row(1).transpose();
  A.col(5) = extendedFootJacobian(rabbit(), ws, qe, true).row(1).transpose();
  const Eigen::Matrix<double, 6, 1> s = A.colPivHouseholderQr().solve(ws.He);
  EXPECT_LE((A * s - ws.He).norm(), 1e-9);
  return {s.head<4>(), s[4], s[5]};
}

// Runs `seconds` of the plant at 1 kHz with u = u_ff + Kp (x_ref - q) - Kd dq on the four joints (Kp = 400 N m/rad,
// Kd = 20 N m s/rad: a stiff posture, since constant torques alone leave the joints without stiffness and the
// posture is unstable); returns the largest hip and joint deviations from the start. With an exact feedforward the
// PD part goes to zero and the robot stays where it was put (up to the contact's settling); with a wrong one it
// sags by (error / Kp).
struct Drift {
  double hip = 0.0, joints = 0.0, pd_torque = 0.0;  // pd_torque: |Kp e - Kd de| at the end (N m)
  int touchdowns = 0;
};
Vec10 relabelState(const Vec10& x) { return (Vec10() << relabel(x.head<5>()), relabel(x.tail<5>())).finished(); }
Vec4 relabelTorque(const Vec4& u) { return Vec4(u[1], u[0], u[3], u[2]); }
// x_ref and u_ff in the labelling of the stance leg at the start; relabelled when a touch-down switches it.
Drift hold(MujocoPlant& plant, const Vec10& x_ref, const Vec4& u_ff, double seconds) {
  const Vec2 hip0 = plant.measure().hip;
  const int stance0 = plant.measure().stance;
  Drift d;
  const int n = static_cast<int>(std::lround(seconds / 1e-3));
  Vec4 pd = Vec4::Zero();
  for (int k = 0; k < n; ++k) {
    const bool same = plant.measure().stance == stance0;
    const Vec10 ref = same ? x_ref : relabelState(x_ref);
    const Vec10 xm = plant.measure().x;
    for (int i = 0; i < 4; ++i) pd[i] = 400.0 * (ref[i] - xm[i]) - 20.0 * xm[5 + i];
    const PlantMeasurement& m = plant.advance((same ? u_ff : relabelTorque(u_ff)) + pd, 1e-3);
    d.touchdowns += m.touchdown;
    const Vec10 x = m.stance == stance0 ? m.x : relabelState(m.x);
    d.hip = std::max(d.hip, (m.hip - hip0).norm());
    d.joints = std::max(d.joints, (x.head<5>() - x_ref.head<5>()).cwiseAbs().maxCoeff());
  }
  d.pd_torque = pd.cwiseAbs().maxCoeff();
  return d;
}

// Both feet down, feedforward torques from our model's gravity terms (+ the PD): over 2 s the hip moves less than
// 0.1 mm (the contact settles by ~1e-5 m at the default solref), the joints less than 1e-4 rad, and each foot carries
// our model's N. Without the feedforward the same PD sags by ~1 mm and 1e-2 rad.
TEST(MujocoPlant, StandsStillOnTwoFeetWithGravityCompensation) {
  const Vec10 x = doubleSupport(0.3);
  const Statics st = doubleSupportStatics(x);
  const double mg = rabbit().totalMass() * 9.81;
  EXPECT_NEAR(st.N1 + st.N2, mg, 1e-9);
  MujocoPlant plant(rabbit());
  plant.reset(x, 1, Vec2::Zero());
  EXPECT_NEAR(plant.measure().feet[1].position[1], 0.0, 1e-14);  // the other foot is on the ground too
  const Drift d = hold(plant, x, st.u, 2.0);
  const PlantMeasurement& m = plant.measure();
  std::printf("two feet, 2 s: hip drift %.2e m, joint drift %.2e rad, PD torque %.2e N m, %d touch-downs; N %.4f "
              "%.4f N (ours %.4f %.4f), F %.2e %.2e N, slip %.2e %.2e m\n",
              d.hip, d.joints, d.pd_torque, d.touchdowns, m.feet[0].force_mean[1], m.feet[1].force_mean[1], st.N1, st.N2,
              m.feet[0].force_mean[0], m.feet[1].force_mean[0], m.feet[0].slip, m.feet[1].slip);
  EXPECT_LE(d.hip, 1e-4);
  EXPECT_LE(d.joints, 1e-4);
  EXPECT_NEAR(m.feet[0].force_mean[1], st.N1, 1e-3 * mg);
  EXPECT_NEAR(m.feet[1].force_mean[1], st.N2, 1e-3 * mg);
  EXPECT_LE(std::abs(m.feet[0].force_mean[0]) + std::abs(m.feet[1].force_mean[0]), 1e-3 * mg);
  EXPECT_LE(std::abs(m.feet[0].slip) + std::abs(m.feet[1].slip), 1e-5);
  // The front foot (leg 2, 0.24 m ahead) settles into the ground: descending, armed, loaded: a touch-down.
  EXPECT_EQ(d.touchdowns, 1);
  EXPECT_EQ(m.stance, 2);
  plant.reset(x, 1, Vec2::Zero());
  const Drift no_ff = hold(plant, x, Vec4::Zero(), 2.0);
  std::printf("two feet, PD only: hip drift %.2e m, joint drift %.2e rad\n", no_ff.hip, no_ff.joints);
  EXPECT_GE(no_ff.hip, 5e-4);
  EXPECT_GE(no_ff.joints, 5e-3);
}

// One foot down: stance tibia vertical, the swing leg lifted, the torso leaned so that the COM is above the stance
// foot; feedforward u = G(q)[0:4] of our pinned model (G(q)[4] = 0 there) + the PD. The PD makes the robot one
// rigid body, but an inverted pendulum on a sphere (no ankle): it stays only if MuJoCo's COM and contact point are
// ours.
TEST(MujocoPlant, StandsStillOnOneFootWithGravityCompensation) {
  RabbitWorkspace ws(rabbit());
  Vec10 x = Vec10::Zero();
  x[kQ32] = -0.5;  // swing femur forward
  x[kQ42] = 0.9;   // swing knee bent: the foot lifted
  x[kQ31] = 0.1;
  auto comAhead = [&](double t) {  // torso angle t, stance tibia kept vertical
    x[kQ1] = t;
    x[kQ41] = -(t + x[kQ31]);
    return points(rabbit(), ws, x.head<5>()).com[0];
  };
  double lo = -0.5, hi = 0.5;  // bisection on the torso angle for the COM above the stance foot
  ASSERT_LT(comAhead(lo) * comAhead(hi), 0.0);
  const bool lo_negative = comAhead(lo) < 0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((comAhead(mid) < 0) == lo_negative ? lo : hi) = mid;
  }
  EXPECT_LE(std::abs(comAhead(0.5 * (lo + hi))), 1e-12);
  ASSERT_GT(swingFootHeight(rabbit(), ws, x.head<5>()), 0.05);
  pinnedDynamics(rabbit(), ws, x.head<5>(), Vec5::Zero());
  const Vec4 u = ws.H.head<4>();
  EXPECT_LE(std::abs(ws.H[4]), 1e-10);
  MujocoPlant plant(rabbit());
  plant.reset(x, 1, Vec2::Zero());
  const Drift d = hold(plant, x, u, 2.0);
  const PlantMeasurement& m = plant.measure();
  const double mg = rabbit().totalMass() * 9.81;
  std::printf("one foot, 2 s: hip drift %.2e m, joint drift %.2e rad, PD torque %.2e N m; N %.4f N (m g %.4f), "
              "F %.2e N, slip %.2e m\n",
              d.hip, d.joints, d.pd_torque, m.stanceFoot().force_mean[1], mg, m.stanceFoot().force_mean[0],
              m.stanceFoot().slip);
  EXPECT_LE(d.hip, 1e-3);
  EXPECT_LE(d.joints, 1e-3);
  EXPECT_NEAR(m.stanceFoot().force_mean[1], mg, 1e-3 * mg);
  EXPECT_EQ(m.swingFoot().contact_substeps, 0);
  EXPECT_EQ(m.stanceFoot().contact_substeps, m.substeps);
}

// Dropped from 3 cm onto both feet with a joint PD about the double-support posture: the contact impulse is the
// change of the robot's vertical momentum plus its weight's impulse (our model's momentum, MuJoCo's forces), and
// at rest the feet carry m g.
// The same for every integrator, solver and cone (the rk4 path integrates with mj_RungeKutta after the force is
// read, the others with mj_step2). The impulse balance holds to `balance_tol` of m g t: 1e-3 (measured 1.4e-6 with
// the defaults), 5e-3 for rk4, whose sampled force is its first stage's while its step uses four (measured 1.2e-3).
void drop(const MujocoSettings& settings, const char* what, double balance_tol = 1e-3) {
  SCOPED_TRACE(what);
  std::printf("%s: ", what);
  const Vec10 x0 = doubleSupport(0.3);
  const Statics st = doubleSupportStatics(x0);
  const double m_total = rabbit().totalMass(), mg = m_total * 9.81;
  MujocoPlant plant(rabbit(), settings);
  plant.reset(x0, 1, Vec2(0.0, 0.03));
  model::Workspace ws(rabbit().floating());
  const double p0 = model::linearMomentum(rabbit().floating(), ws, plant.qFloating(), plant.vFloating())[1];
  EXPECT_EQ(p0, 0.0);
  double impulse = 0.0, impulse_x = 0.0, first_contact = -1.0, late_N = 0.0, peak = 0.0;
  int late = 0;
  const double T = 1e-3;
  for (int k = 0; k < 2000; ++k) {
    const PlantMeasurement& m = plant.measure();
    Vec4 u = st.u;
    for (int i = 0; i < 4; ++i) u[i] += 400.0 * (x0[i] - m.x[i]) - 20.0 * m.x[5 + i];
    plant.advance(u, T);
    const PlantMeasurement& n = plant.measure();
    // The stance leg may switch at the landing (the front foot is armed): sum both feet, by MuJoCo leg.
    const double N = n.feet[0].force_mean[1] + n.feet[1].force_mean[1];
    impulse += N * T;
    impulse_x += (n.feet[0].force_mean[0] + n.feet[1].force_mean[0]) * T;
    peak = std::max(peak, n.feet[0].normal_max + n.feet[1].normal_max);
    if (first_contact < 0 && N > 0) first_contact = n.time;
    if (k >= 1800) late_N += N, ++late;
  }
  const Vec2 p = model::linearMomentum(rabbit().floating(), ws, plant.qFloating(), plant.vFloating());
  const double t = plant.measure().time;
  const double balance = impulse - mg * t - p[1];  // int N dt - m g t = p_z(t) - p_z(0)
  std::printf("drop 3 cm: first contact %.4f s (free fall %.4f s), peak N %.1f N, impulse %.4f N s, m g t %.4f N s, "
              "p_z %.2e: balance %.2e N s; x: impulse %.2e vs p_x %.2e; mean N over the last 0.2 s %.4f (m g %.4f)\n",
              first_contact, std::sqrt(2 * 0.03 / 9.81), peak, impulse, mg * t, p[1], balance, impulse_x, p[0],
              late_N / late, mg);
  EXPECT_NEAR(first_contact, std::sqrt(2 * 0.03 / 9.81), 2e-3);
  EXPECT_LE(std::abs(balance), balance_tol * mg * t);
  EXPECT_LE(std::abs(impulse_x - p[0]), 1e-3 * mg * t);
  EXPECT_NEAR(late_N / late, mg, 1e-3 * mg);
  EXPECT_GT(peak, 1.5 * mg);  // the landing is an impact, not a quasi-static touch
}

TEST(MujocoPlant, DroppedRobotsContactForceIsItsWeight) { drop({}, "defaults"); }

TEST(MujocoPlant, DroppedRobotsContactForceIsItsWeightForEveryIntegratorSolverAndCone) {
  MujocoSettings s;
  s.integrator = MujocoIntegrator::kRK4;
  drop(s, "rk4", 5e-3);
  s.integrator = MujocoIntegrator::kImplicit;
  drop(s, "implicit");
  s = {};
  s.solver = MujocoSolver::kCG;
  drop(s, "cg");
  s.solver = MujocoSolver::kPGS;
  drop(s, "pgs");
  s = {};
  s.cone = MujocoCone::kPyramidal;
  drop(s, "pyramidal");
}

// Touch-down: dropped onto both feet (joint PD about the pose), the front foot's guard is armed (ahead,
// descending), so with the rear leg as stance the stance switches to the front leg at the landing; with the front
// leg as stance the swing foot is behind, never armed, and the stance stays.
TEST(MujocoPlant, TouchdownNeedsAnArmedGuardAndTheForceThreshold) {
  const Vec10 x0 = doubleSupport(0.3);  // leg 1 behind the hip, leg 2 0.8 sin(0.3) = 0.236 m ahead of leg 1
  const Statics st = doubleSupportStatics(x0);
  MujocoPlant plant(rabbit());
  for (int stance : {1, 2}) {
    // Leg 2 as stance: the same pose in the relabelled coordinates, the stance foot the front one.
    const Vec10 x = stance == 1 ? x0 : (Vec10() << relabel(x0.head<5>()), Vec5::Zero()).finished();
    const Vec4 u0 = stance == 1 ? st.u : Vec4(st.u[1], st.u[0], st.u[3], st.u[2]);
    plant.reset(x, stance, Vec2(stance == 1 ? 0.0 : 0.8 * std::sin(0.3), 0.01));
    // Falling at 0.3 m/s (the base; x has the stance foot at rest by construction).
    Vec7 v = plant.vFloating();
    v[1] = -0.3;
    plant.setState(plant.qFloating(), v, stance);
    int touchdowns = 0, landing = -1;
    double landing_force = 0.0, first_contact = -1.0;
    for (int k = 0; k < 300; ++k) {
      const Vec10 xm = plant.measure().x;
      const Vec10 ref = plant.measure().stance == stance ? x : (Vec10() << relabel(x.head<5>()), Vec5::Zero()).finished();
      const Vec4 ug = plant.measure().stance == stance ? u0 : Vec4(u0[1], u0[0], u0[3], u0[2]);
      Vec4 u = ug;
      for (int i = 0; i < 4; ++i) u[i] += 400.0 * (ref[i] - xm[i]) - 20.0 * xm[5 + i];
      const PlantMeasurement& m = plant.advance(u, 1e-3);
      if (first_contact < 0 && (m.feet[0].contact_substeps > 0 || m.feet[1].contact_substeps > 0)) first_contact = k;
      if (m.touchdown) {
        ++touchdowns;
        landing = k;
        landing_force = m.feet[1].normal_max;  // the landing foot is MuJoCo's leg 2
        EXPECT_EQ(m.stance, 2);
        EXPECT_GE(m.touchdown_substep, 0);
        EXPECT_LT(m.touchdown_substep, m.substeps);
      }
    }
    std::printf("stance %d: first contact in period %.0f, %d touch-downs (period %d), landing foot's peak N %.1f N\n",
                stance, first_contact, touchdowns, landing, landing_force);
    const PlantMeasurement& m = plant.measure();
    EXPECT_EQ(m.stance, 2);
    if (stance == 1) {
      EXPECT_EQ(touchdowns, 1);
      EXPECT_LE(landing - first_contact, 1);  // within a period of the contact's start
      EXPECT_GT(landing_force, plant.settings().touchdown_force);
      // x is relabelled: its stance hip and knee are MuJoCo's hip_2 and knee_2.
      EXPECT_EQ(m.x[kQ31], plant.qFloating()[4]);
      EXPECT_EQ(m.x[kQ32], plant.qFloating()[3]);
      EXPECT_EQ(m.x[kQ41], plant.qFloating()[6]);
      EXPECT_EQ(m.stance_foot, m.feet[1].position);
      EXPECT_LE(std::abs(m.stanceFoot().slip), 1e-3);
    } else {
      EXPECT_EQ(touchdowns, 0);
    }
  }
}

TEST(MujocoPlant, ThePeriodMustBeWholeTimesteps) {
  MujocoPlant plant(rabbit());
  EXPECT_EQ(plant.substeps(1e-3), 2);
  EXPECT_THROW(plant.substeps(0.7e-3), std::invalid_argument);
  EXPECT_THROW(plant.reset(Vec10::Zero(), 3, Vec2::Zero()), std::invalid_argument);
  // The walk's period is a difference of clocks: t_anchor + k T minus MuJoCo's time, which sums its timesteps. After
  // 16 000 steps of 0.5 ms the sum is off by 1.7e-12 s: a whole period still (a 6.7 s walk was refused as an
  // internal error with the tolerance relative to the period, 1e-12 s).
  double t = 0.0;
  for (int i = 0; i < 16000; ++i) t += 0.0005;
  const double period = (8.0 + 0.001) - t;
  EXPECT_GT(std::abs(period - 1e-3), 1e-9 * 1e-3) << "the drift this case is about";
  EXPECT_EQ(plant.substeps(period), 2);
}

// --- the `plant:` section ------------------------------------------------------------------------------------

std::string errorOf(const std::string& yaml) {
  try {
    parseExperimentConfig(yaml, "cfg.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PlantConfig, BadValuesNameTheField) {
  EXPECT_EQ(errorOf("plant: {friction: -1}"), "cfg.yaml: plant.friction: expected a value in (0, 3], got -1");
  EXPECT_EQ(errorOf("plant: {solver: gauss}"), "cfg.yaml: plant.solver: expected newton or cg or pgs, got 'gauss'");
  EXPECT_EQ(errorOf("plant: {kind: bullet}"), "cfg.yaml: plant.kind: expected rigid or mujoco, got 'bullet'");
  EXPECT_EQ(errorOf("plant: {integrator: rk45}"),
            "cfg.yaml: plant.integrator: expected euler or rk4 or implicit, got 'rk45'");
  EXPECT_EQ(errorOf("plant: {cone: round}"), "cfg.yaml: plant.cone: expected elliptic or pyramidal, got 'round'");
  EXPECT_EQ(errorOf("plant: {timestep: fast}"), "cfg.yaml: plant.timestep: expected a number, got 'fast'");
  EXPECT_EQ(errorOf("plant: {solref: 0.005}"),
            "cfg.yaml: plant.solref: expected a list [time constant s, damping ratio], got '0.005'");
  EXPECT_EQ(errorOf("plant: {solref: [0.0008, 1]}"),
            "cfg.yaml: plant.solref: expected a time constant in [2 timestep, 1] s (timestep 0.0005 s), got 0.0008");
  EXPECT_EQ(errorOf("plant: {solimp: [0.9, 0.8, 0.001, 0.5, 2]}"),
            "cfg.yaml: plant.solimp: expected dmax in [dmin, 1), got 0.8");
  EXPECT_EQ(errorOf("plant: {foot_radius: 0}"), "cfg.yaml: plant.foot_radius: expected a value in (0, 0.05] m, got 0");
  EXPECT_EQ(errorOf("plant: {touchdown_force: -5}"),
            "cfg.yaml: plant.touchdown_force: expected a value in (0, 300] N, got -5");
  EXPECT_EQ(errorOf("plant: {solver_iterations: 2.5}"),
            "cfg.yaml: plant.solver_iterations: expected an integer in [1, 10000], got '2.5'");
  EXPECT_EQ(errorOf("plant: {frction: 1}").rfind("cfg.yaml: plant.frction: unknown key (expected one of: ", 0), 0u);
  EXPECT_EQ(errorOf("plant: {kind: mujoco, timestep: 0.0003}"),
            "cfg.yaml: plant.timestep: expected a divisor of simulation.control_period, got 0.0003");
  EXPECT_EQ(errorOf("plant: 3"), "cfg.yaml: plant: expected a mapping, got '3'");
  EXPECT_EQ(errorOf("plant: {kind: mujoco, timestep: 0.00025, solref: [0.002, 0.9]}"), "");
}

TEST(PlantConfig, DefaultsAndRoundTrip) {
  const ExperimentConfig d = parseExperimentConfig("", "none");
  EXPECT_EQ(d.plant.kind, PlantKind::Rigid);
  EXPECT_EQ(d.plant.mujoco.timestep, 0.0005);
  EXPECT_EQ(d.plant.mujoco.timeconst, 0.005);
  const ExperimentConfig c = parseExperimentConfig(
      "plant: {kind: mujoco, timestep: 0.00025, solver: pgs, solver_iterations: 50, solver_tolerance: 1e-9, "
      "integrator: rk4, cone: pyramidal, friction: 1.0, solref: [0.002, 0.7], solimp: [0.8, 0.9, 0.002, 0.4, 3], "
      "foot_radius: 0.01, touchdown_force: 20}",
      "a.yaml");
  const ExperimentConfig r = parseExperimentConfig(toYaml(c), "b.yaml");
  EXPECT_EQ(toYaml(r.plant), toYaml(c.plant));
  EXPECT_EQ(r.plant.kind, PlantKind::Mujoco);
  EXPECT_EQ(r.plant.mujoco.solver, MujocoSolver::kPGS);
  EXPECT_EQ(r.plant.mujoco.integrator, MujocoIntegrator::kRK4);
  EXPECT_EQ(r.plant.mujoco.cone, MujocoCone::kPyramidal);
  EXPECT_EQ(r.plant.mujoco.solimp[4], 3.0);
  EXPECT_EQ(r.plant.mujoco.dampratio, 0.7);
  EXPECT_EQ(r.plant.mujoco.touchdown_force, 20.0);
  EXPECT_NE(toJson(c).find("\"plant\":{\"cone\":\"pyramidal\""), std::string::npos) << toJson(c);
}

}  // namespace
