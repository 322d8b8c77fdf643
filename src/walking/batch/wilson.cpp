// The Wilson score interval.
#include "rcbf/walking/batch/wilson.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::walking {

Interval wilsonInterval(int successes, int n, double z) {
  if (n < 0 || successes < 0 || successes > n)
    throw std::invalid_argument("wilsonInterval: expected 0 <= successes <= n, got " + std::to_string(successes) +
                                " of " + std::to_string(n));
  if (!(z > 0.0)) throw std::invalid_argument("wilsonInterval: expected z > 0");
  if (n == 0) return {0.0, 1.0};
  const double p = static_cast<double>(successes) / n, z2 = z * z, nn = static_cast<double>(n);
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  // At p = 0 (p = 1) the lower (upper) limit is 0 (1) exactly; the formula leaves round-off there.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == n ? 1.0 : std::min(1.0, centre + half)};
}

}  // namespace rcbf::walking
