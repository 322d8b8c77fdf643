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
