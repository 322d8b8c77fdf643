#pragma once
// The Wilson score interval of a success rate (Wilson 1927; Brown, Cai, DasGupta, "Interval estimation for a
// binomial proportion", Statist. Sci. 2001): the interval campaigns and the stress suite report.
namespace rcbf::walking {

struct Interval {
  double lo = 0.0, hi = 1.0;
};

// The Wilson score interval of a binomial proportion (successes of n) at normal quantile z (1.96: 95 %):
// centre (p + z^2 / 2n) / (1 + z^2 / n), half-width z sqrt(p (1 - p) / n + z^2 / 4n^2) / (1 + z^2 / n).
// n = 0 gives [0, 1]. Throws std::invalid_argument unless 0 <= successes <= n and z > 0.
Interval wilsonInterval(int successes, int n, double z = 1.959963984540054);

}  // namespace rcbf::walking
