#include "rcbf/control/barrier.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::control {

double positionBarrierValue(double gamma_b, double g, double g_dot) {
  if (!(gamma_b > 0.0) || !std::isfinite(gamma_b))
    throw std::invalid_argument("positionBarrier: gamma_b = " + std::to_string(gamma_b) + ", expected > 0 (eq. 20)");
  return gamma_b * g + g_dot;  // eq. (20): h = gamma_b g + g'
}

PositionBarrier positionBarrier(double gamma_b, double g, double Lfg, double Lf2g) {
  // eq. (20): h = gamma_b g + g',  h' = gamma_b g' + g''.
  const double h = positionBarrierValue(gamma_b, g, Lfg);
  return {h, gamma_b * Lfg + Lf2g};
}

void setPositionBarrier(double gamma_b, double g, double Lfg, double Lf2g,
                        const ConstRowRef& LgLfg, int j, Eigen::VectorXd& h,
                        Eigen::VectorXd& Lfh, Eigen::MatrixXd& Lgh) {
  if (j < 0 || j >= h.size() || j >= Lfh.size() || j >= Lgh.rows())
    throw std::invalid_argument("setPositionBarrier: barrier index " + std::to_string(j) + " out of range");
  if (LgLfg.size() != Lgh.cols())
    throw std::invalid_argument("setPositionBarrier: LgLfg has " + std::to_string(LgLfg.size()) +
                                " columns, expected " + std::to_string(Lgh.cols()));
  const PositionBarrier b = positionBarrier(gamma_b, g, Lfg, Lf2g);
  h(j) = b.h;
  Lfh(j) = b.Lfh;
  Lgh.row(j) = LgLfg;  // L_g h = L_g L_f g  (L_g g = 0)
}

const char* toString(BarrierKind kind) {
  switch (kind) {
    case BarrierKind::Reciprocal: return "reciprocal";
    case BarrierKind::Exponential: return "exponential";
  }
  return "unknown";
}

BarrierRow barrierRow(const BarrierSettings& s, double h, double Lfh,
                      const ConstRowRef& Lgh, RowRef LgB) {
  BarrierRow row;
  row.kappa = s.gamma * h;  // gamma / B with B = 1/h, or gamma h (exponential)
  if (s.kind == BarrierKind::Reciprocal && h > s.h_floor) {
    // eqs. (16-17): B = 1/h, B' = -h'/h^2.
    row.B = 1.0 / h;
    row.scale = -1.0 / (h * h);
  } else {
    // exponential CBF h' >= -gamma h, written as B' <= gamma h with B = -h.
    row.B = -h;
    row.scale = -1.0;
    row.used_exponential_fallback = (s.kind == BarrierKind::Reciprocal);
  }
  row.LfB = row.scale * Lfh;
  LgB.noalias() = row.scale * Lgh;
  return row;
}

}  // namespace rcbf::control
