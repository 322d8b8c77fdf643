// Contact rows (eq. 12) against the force they constrain: b_c - A_c u equals the margins of lambda(u).
#include "../../common/data_root.hpp"
#include "rcbf/walking/robot/contact.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace rcbf::walking;

TEST(Contact, RowsAreTheMarginsOfTheGroundReaction) {
  const Rabbit rabbit = Rabbit::load(rcbf::walking::defaultModelPath());
  RabbitWorkspace ws(rabbit);
  const ContactLimits lim = contactLimits(rabbit, 0.1, 0.8);
  EXPECT_NEAR(lim.min_normal, 0.1 * 32.0 * 9.81, 1e-12);
  Vec10 x;
  x << -0.3, 0.2, 0.25, 0.6, 0.1, 1.0, -2.0, 0.5, 1.5, -0.3;
  const GroundReaction gr = groundReaction(rabbit, ws, x);
  const ContactRows rows = contactRows(gr, lim);
  for (int k = 0; k < 5; ++k) {
    const Vec4 u(40.0 * std::sin(k), -60.0 * std::cos(2 * k), 25.0 * k - 50.0, 10.0);
    const Vec2 lambda = groundReactionForce(rabbit, ws, x, u);
    const Eigen::Vector3d m = contactMargins(lambda, lim);
    EXPECT_LT((rows.b - rows.A * u - m).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NEAR(m(0), lambda(1) - lim.min_normal, 1e-12);
    EXPECT_NEAR(std::min(m(1), m(2)), 0.8 * lambda(1) - std::abs(lambda(0)), 1e-12);
  }
}

// The pull row (ContactLimits::pull_mass): row 0 asks N >= delta_N + m_c a_c, a_c = stanceFootPull at the state;
// the friction rows and, with m_c = 0, every row are the paper's bit for bit.
TEST(Contact, PullRowRaisesTheNormalBoundByThePull) {
  const Rabbit rabbit = Rabbit::load(rcbf::walking::defaultModelPath());
  RabbitWorkspace ws(rabbit);
  ContactLimits lim = contactLimits(rabbit, 0.15, 0.7);
  Vec10 x;
  x << -0.3, 0.2, 0.25, 0.6, 0.1, 1.0, -2.0, 0.5, 1.5, -0.3;
  const GroundReaction gr = groundReaction(rabbit, ws, x);
  const ContactRows paper = contactRows(gr, lim);
  const double a_c = stanceFootPull(rabbit, x.head<5>(), x.tail<5>());
  // w_f = dq1 + dq31 = 0.7, w_t = w_f + dq41 = 1.2 at q1 + q31 = -0.2, q1 + q31 + q41 = 0.05 rad.
  EXPECT_NEAR(a_c, 0.49 * 0.4 * std::cos(-0.2) + 1.44 * 0.4 * std::cos(0.05), 1e-14);
  EXPECT_TRUE(contactRows(gr, lim, a_c).A == paper.A);
  EXPECT_TRUE(contactRows(gr, lim, a_c).b == paper.b);  // pull_mass 0: the pull is ignored
  lim.pull_mass = 100.0;
  const ContactRows pull = contactRows(gr, lim, a_c);
  EXPECT_TRUE(pull.A == paper.A);
  EXPECT_NEAR(paper.b(0) - pull.b(0), 100.0 * a_c, 1e-12);
  EXPECT_EQ(pull.b(1), paper.b(1));
  EXPECT_EQ(pull.b(2), paper.b(2));
  const Vec4 u(10.0, -20.0, 5.0, 30.0);
  const Vec2 lambda = groundReactionForce(rabbit, ws, x, u);
  EXPECT_NEAR(pull.b(0) - pull.A.row(0).dot(u), lambda(1) - lim.min_normal - 100.0 * a_c, 1e-9);
}

TEST(Contact, LoadDoesNotChangeTheNominalLimit) {
  rcbf::walking::Options o;
  o.load_mass = 15.0;
  const Rabbit loaded = Rabbit::load(rcbf::walking::defaultModelPath(), o);
  EXPECT_NEAR(contactLimits(loaded).min_normal, 0.1 * 32.0 * 9.81, 1e-12);
}

TEST(Contact, RejectsBadLimits) {
  const Rabbit rabbit = Rabbit::load(rcbf::walking::defaultModelPath());
  EXPECT_THROW(contactLimits(rabbit, -0.1, 0.8), std::invalid_argument);
  EXPECT_THROW(contactLimits(rabbit, 0.1, 0.0), std::invalid_argument);
}

}  // namespace
