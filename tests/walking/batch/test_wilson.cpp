// The Wilson score interval against published values (Newcombe 1998: 81/263, 15/148, 0/20, 1/29, 29/29; and the
// often-quoted 0/10 upper limit 0.2775), a closed form at p = 1, symmetry and bad input.
#include "rcbf/walking/batch/wilson.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace rcbf::walking;

TEST(Wilson, PublishedValues) {
  struct Case {
    int k, n;
    double lo, hi;
  };
  // Newcombe (1998), "Two-sided confidence intervals for the single proportion", Statist. Med. 17, Table II,
  // method 3 (score, no continuity correction), to 4 decimals.
  const Case cases[] = {{81, 263, 0.2553, 0.3662}, {15, 148, 0.0624, 0.1605}, {0, 20, 0.0000, 0.1611},
                        {1, 29, 0.0061, 0.1718},   {29, 29, 0.8830, 1.0000},  {0, 10, 0.0000, 0.2775}};
  for (const Case& c : cases) {
    const Interval w = wilsonInterval(c.k, c.n);
    EXPECT_NEAR(w.lo, c.lo, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(w.hi, c.hi, 5e-5) << c.k << "/" << c.n;
  }
}

TEST(Wilson, CampaignRatesAndLimits) {
  // 100/100: lower limit n / (n + z^2) = 100 / 103.8415 (closed form at p = 1).
  const double z = 1.959963984540054;
  EXPECT_NEAR(wilsonInterval(100, 100).lo, 100.0 / (100.0 + z * z), 1e-15);
  EXPECT_EQ(wilsonInterval(100, 100).hi, 1.0);
  // Symmetry: k of n mirrors n - k of n.
  const Interval a = wilsonInterval(9, 100), b = wilsonInterval(91, 100);
  EXPECT_NEAR(a.lo, 1.0 - b.hi, 1e-15);
  EXPECT_NEAR(a.hi, 1.0 - b.lo, 1e-15);
  // The estimate lies inside; n = 0 is the whole interval.
  EXPECT_LT(a.lo, 0.09);
  EXPECT_GT(a.hi, 0.09);
  EXPECT_EQ(wilsonInterval(0, 0).lo, 0.0);
  EXPECT_EQ(wilsonInterval(0, 0).hi, 1.0);
  EXPECT_THROW(wilsonInterval(3, 2), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(-1, 2), std::invalid_argument);
  EXPECT_THROW(wilsonInterval(1, 2, 0.0), std::invalid_argument);
}
