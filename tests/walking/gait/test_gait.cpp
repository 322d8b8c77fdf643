// The gait layer against independent computations: finite differences of the virtual constraints (eq. 2),
// geometry of the phase variable and of the pre-impact configuration, hybrid invariance, the zero dynamics
// orbit against a time-domain simulation of the full model, and the gait file format (the committed default gait
// under the gait check: tests/walking/stance/test_gait_check.cpp).
#include "../../common/data_root.hpp"
#include "rcbf/walking/gait/gait_optimizer.hpp"
#include "rcbf/walking/robot/contact.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace {

using namespace rcbf::walking;

const Rabbit& rabbit() {
  static const Rabbit r = Rabbit::load(rcbf::walking::defaultModelPath());
  return r;
}

const GaitFile& defaultGait() {
  static const GaitFile g = loadGait(defaultGaitPath());
  return g;
}

// A state near the gait: on Z at phase fraction s, perturbed.
Vec10 nearGait(const Gait& g, double s, double amplitude) {
  Vec10 x = surfaceState(g, g.phase.theta_plus + s * g.phase.range(), 1.1);
  for (int i = 0; i < kNx; ++i) x(i) += amplitude * std::sin(3.1 * i + 7.0 * s);
  return x;
}

TEST(Gait, PhaseAngleIsTheStanceFootToHipAngle) {
  RabbitWorkspace ws(rabbit());
  const Gait& g = defaultGait().gait;
  for (double s : {0.0, 0.3, 0.8, 1.0}) {
    const Vec10 x = nearGait(g, s, 0.2);
    const Points p = points(rabbit(), ws, x.head<5>());
    const Vec2 r = p.hip - p.stance_foot;
    EXPECT_NEAR(phaseAngle(g.phase, x.head<5>()), std::atan2(r.x(), r.y()), 1e-13);
  }
}

TEST(Gait, OutputDerivativesMatchFiniteDifferences) {
  RabbitWorkspace ws(rabbit());
  const Gait& g = defaultGait().gait;
  const Vec4 u(12.0, -30.0, 25.0, -8.0);
  for (double s : {0.1, 0.5, 0.9}) {
    const Vec10 x = nearGait(g, s, 0.05);
    const Vec5 q = x.head<5>(), dq = x.tail<5>();
    pinnedDynamics(rabbit(), ws, q, dq);
    OutputTerms o;
    outputDynamics(g, q, dq, ws.D, ws.H, o);
    const Vec5 ddq = acceleration(rabbit(), ws, x, u);
    // y' against a central difference of y along dq; y'' along the flow x' = [dq; ddq].
    const double h = 1e-6;
    OutputTerms p, m;
    outputKinematics(g, q + h * dq, dq + h * ddq, p);
    outputKinematics(g, q - h * dq, dq - h * ddq, m);
    EXPECT_LT(((p.y - m.y) / (2 * h) - o.dy).cwiseAbs().maxCoeff(), 1e-8);
    const Vec4 ddy = (p.dy - m.dy) / (2 * h);
    EXPECT_LT((ddy - (o.Lf2y + o.LgLfy * u)).cwiseAbs().maxCoeff(), 1e-6) << "s = " << s;
    // The decoupling matrix is invertible near the gait (eq. 3).
    EXPECT_GT(std::abs(o.LgLfy.determinant()), 1e-6);
  }
}

TEST(Gait, SurfacePointDerivativesMatchFiniteDifferences) {
  const Gait& g = defaultGait().gait;
  const double h = 1e-6;
  for (double s : {0.05, 0.5, 0.95}) {
    const double th = g.phase.theta_plus + s * g.phase.range();
    const SurfacePoint a = surfacePoint(g, th), p = surfacePoint(g, th + h), m = surfacePoint(g, th - h);
    EXPECT_LT(((p.q - m.q) / (2 * h) - a.dq_dtheta).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT(((p.dq_dtheta - m.dq_dtheta) / (2 * h) - a.ddq_dtheta2).cwiseAbs().maxCoeff(), 1e-7);
    OutputTerms o;
    outputKinematics(g, a.q, a.dq_dtheta, o);
    EXPECT_LT(o.y.cwiseAbs().maxCoeff(), 1e-14);   // on Z
    EXPECT_LT(o.dy.cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_NEAR(o.phase.theta, th, 1e-14);
  }
}

TEST(Gait, PreImpactConfigurationPutsTheSwingFootOnTheGround) {
  RabbitWorkspace ws(rabbit());
  for (double L : {0.3, 0.45, 0.6}) {
    const Vec5 q = preImpactConfiguration(rabbit(), L, 0.15, 0.3, 0.1);
    const Points p = points(rabbit(), ws, q);
    EXPECT_NEAR((p.swing_foot - p.stance_foot).x(), L, 1e-14);
    EXPECT_NEAR((p.swing_foot - p.stance_foot).y(), 0.0, 1e-14);
    EXPECT_NEAR(q(kQ1), 0.15, 0.0);
  }
  EXPECT_THROW(preImpactConfiguration(rabbit(), 2.0, 0.0, 0.0, 0.0), std::invalid_argument);
}

TEST(Gait, HybridInvarianceHoldsByConstruction) {
  RabbitWorkspace ws(rabbit());
  GaitOptimizerSettings s;
  const Gait g = gaitFromParameters(rabbit(), ws, s, initialGaitParameters(rabbit(), ws, s));
  EXPECT_LT(hybridInvarianceResidual(rabbit(), ws, g), 1e-13);
  EXPECT_LT(hybridInvarianceResidual(rabbit(), ws, defaultGait().gait), 1e-12);
  // Round trip of the decision vector.
  const Eigen::VectorXd p = gaitParameters(g, 0.9);
  const Gait g2 = gaitFromParameters(rabbit(), ws, s, p);
  EXPECT_LT((g2.alpha - g.alpha).cwiseAbs().maxCoeff(), 1e-14);
}

// Integrates the full model in time with u = u*(x) = -LgLfy^-1 Lf2y (eq. 4) from the orbit's post-impact state:
// the outputs stay at zero and the phase velocity at theta- matches the zero dynamics' fixed point.
TEST(Gait, ZeroDynamicsOrbitMatchesTimeDomainSimulation) {
  RabbitWorkspace ws(rabbit());
  const Gait& g = defaultGait().gait;
  const Orbit o = periodicOrbit(rabbit(), ws, g);
  ASSERT_TRUE(o.exists) << o.reason;
  Vec10 x = o.impact.x_plus;
  auto f = [&](const Vec10& z) {
    pinnedDynamics(rabbit(), ws, z.head<5>(), z.tail<5>());
    OutputTerms out;
    outputDynamics(g, z.head<5>(), z.tail<5>(), ws.D, ws.H, out);
    const Vec4 u = -out.LgLfy.lu().solve(out.Lf2y);
    Vec10 d;
    d << z.tail<5>(), acceleration(rabbit(), ws, z, u);
    return d;
  };
  const double dt = 2e-4;
  double t = 0.0;
  while (phaseAngle(g.phase, x.head<5>()) < g.phase.theta_minus) {
    const Vec10 k1 = f(x), k2 = f(x + 0.5 * dt * k1), k3 = f(x + 0.5 * dt * k2), k4 = f(x + dt * k3);
    x += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += dt;
  }
  // Back to theta- exactly: RK4 steps of the time to go, (theta- - theta) / theta' (Newton on the crossing).
  for (int it = 0; it < 3; ++it) {
    const PhaseState ph = phaseState(g.phase, x.head<5>(), x.tail<5>());
    const double h = (g.phase.theta_minus - ph.theta) / ph.dtheta;
    const Vec10 k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    t += h;
  }
  const PhaseState ph = phaseState(g.phase, x.head<5>(), x.tail<5>());
  EXPECT_NEAR(ph.theta, g.phase.theta_minus, 1e-12);
  EXPECT_NEAR(t, o.properties.step_duration, 1e-6);
  EXPECT_NEAR(ph.dtheta, std::sqrt(o.w_minus), 1e-6);
  OutputTerms out;
  outputKinematics(g, x.head<5>(), x.tail<5>(), out);
  EXPECT_LT(out.y.cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Gait, ZeroDynamicsIntegrationConverges) {
  RabbitWorkspace ws(rabbit());
  const Gait& g = defaultGait().gait;
  const Orbit a = periodicOrbit(rabbit(), ws, g, {100, 26}), b = periodicOrbit(rabbit(), ws, g, {400, 26});
  // RK4 is fourth order: 100 -> 400 steps shrinks the error 256 times; 100 steps are already ~1e-8 accurate.
  EXPECT_NEAR(a.w_minus, b.w_minus, 1e-6 * b.w_minus);
  EXPECT_NEAR(a.properties.step_duration, b.properties.step_duration, 1e-6);
  EXPECT_LT(b.max_unactuated_residual, 1e-9);
}

TEST(GaitFile, RoundTripIsExact) {
  const GaitFile& f = defaultGait();
  const GaitFile g = parseGait(gaitToYaml(f), "round trip");
  EXPECT_EQ((g.gait.alpha - f.gait.alpha).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(g.gait.phase.theta_plus, f.gait.phase.theta_plus);
  EXPECT_EQ(g.properties.torque_cost, f.properties.torque_cost);
  EXPECT_EQ(g.provenance, f.provenance);
}

std::string defaultText() {
  std::ifstream in(defaultGaitPath());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void expectError(const std::string& text, const std::string& needle) {
  try {
    parseGait(text, "bad.yaml");
    ADD_FAILURE() << "no error for " << needle;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml: ", 0), 0u) << e.what();
  }
}

TEST(GaitFile, BadFilesNameTheKeyAndTheExpectation) {
  const std::string t = defaultText();
  expectError(std::regex_replace(t, std::regex("degree: 5"), "degree: 6"),
              "bezier.coefficients.q31: expected a list of degree + 1 = 7 numbers, got 6 entries");
  expectError(std::regex_replace(t, std::regex("degree: 5"), "degree: 2"), "bezier.degree: expected an integer in 3..12");
  expectError(std::regex_replace(t, std::regex("theta_minus: "), "theta_minus: -1 #"),
              "expected theta_minus > theta_plus");
  expectError(std::regex_replace(t, std::regex("  dtheta_plus: "), "  dtheta_plus: -1 #"), "properties.dtheta_plus");
  expectError(std::regex_replace(t, std::regex("  theta_plus: [^\\n]*\\n"), ""), "phase.theta_plus: missing key");
  expectError(std::regex_replace(t, std::regex("    q42: [^\\n]*\\n"), ""), "bezier.coefficients.q42: missing key");
  expectError(std::regex_replace(t, std::regex("rcbf-gait-1"), "other"), "format: expected 'rcbf-gait-1'");
  expectError(std::regex_replace(t, std::regex("  speed: [^\\n]*\\n"), "  speed: fast\n"),
              "properties.speed: expected a number");
  expectError(std::regex_replace(t, std::regex("file: models/rabbit.yaml"), "file: \"models/rabbit\\r.yaml\""),
              "model.file: expected a path without control characters (found byte 0x0d)");
  EXPECT_THROW(loadGait("/nonexistent/gait.yaml"), std::invalid_argument);
}

}  // namespace

// The soft-contact pull row's acceleration (stanceFootPull) is the stance foot's velocity-product acceleration in
// the hip-rooted extended model (extendedFootJdotQdot, an independent computation through the floating tree), on
// random states and with any hip velocity (a translation adds no velocity product), and the second time derivative
// of the foot's height below the hip along q + dq t.
TEST(Gait, StanceFootPullIsTheFootsVelocityProductAcceleration) {
  RabbitWorkspace ws(rabbit());
  std::srand(7);
  auto uniform = [](double a, double b) { return a + (b - a) * (std::rand() / double(RAND_MAX)); };
  double worst = 0.0, worst_fd = 0.0;
  for (int k = 0; k < 200; ++k) {
    Vec5 q, dq;
    for (int i = 0; i < 5; ++i) q(i) = uniform(-0.8, 0.8), dq(i) = uniform(-3.0, 3.0);
    const Vec7 qe = extendedCoordinates(rabbit(), ws, q);
    Vec7 dqe;
    dqe << dq, uniform(-1.0, 1.0), uniform(-1.0, 1.0);
    const double a_tree = extendedFootJdotQdot(rabbit(), ws, qe, dqe, false)(1);
    const double a = stanceFootPull(rabbit(), q, dq);
    worst = std::max(worst, std::abs(a - a_tree));
    // The foot's height relative to the hip along q + dq t, second central difference at t = 0.
    auto z = [&](double t) {
      const Vec5 qt = q + dq * t;
      const Vec7 e = extendedCoordinates(rabbit(), ws, qt);
      return extendedFootPosition(rabbit(), ws, e, false)(1) - e(6);
    };
    const double h = 1e-4;
    worst_fd = std::max(worst_fd, std::abs(a - (z(h) - 2 * z(0) + z(-h)) / (h * h)));
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_fd, 1e-5);
  // At rest there is no pull; a straight leg turning at 2 rad/s as one body pulls (l_f + l_t) w^2 = 3.2 m/s^2.
  EXPECT_EQ(stanceFootPull(rabbit(), Vec5::Zero(), Vec5::Zero()), 0.0);
  Vec5 dq = Vec5::Zero();
  dq(4) = 2.0;
  EXPECT_NEAR(stanceFootPull(rabbit(), Vec5::Zero(), dq), 0.8 * 4.0, 1e-12);
}
