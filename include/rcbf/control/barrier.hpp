#pragma once
// Control barrier functions: the relative-degree-two construction (eq. 20) and the barrier condition in the
// common form  Lf_B + Lg_B u <= kappa  used by the QPs (eqs. 16-17 reciprocal, or the exponential option).
#include <Eigen/Dense>

namespace rcbf::control {

// Row-vector views that accept a row of a column-major matrix (strided) without a copy.
using RowRef = Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;
using ConstRowRef = Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;

// Relative-degree-one safety function built from a position barrier g(x) >= 0 of relative degree two, eq. (20):
//   h = gamma_b g + g',   h' = gamma_b g' + g'' = (gamma_b Lfg + Lf2g) + LgLfg u.
// Inputs are the Lie derivatives of g along the nominal model: Lfg = g' (L_g g = 0 by relative degree two),
// g'' = Lf2g + LgLfg u. For a mechanical system q'' = M^-1 (B u - c): with J = dg/dq, Lfg = J q',
// Lf2g = J' q' - J M^-1 c, LgLfg = J M^-1 B. gamma_b > 0 [1/s]; throws std::invalid_argument otherwise.
struct PositionBarrier {
  double h = 0.0;    // gamma_b g + g'
  double Lfh = 0.0;  // gamma_b Lfg + Lf2g
};
PositionBarrier positionBarrier(double gamma_b, double g, double Lfg, double Lf2g);
// Its value alone, eq. (20): h = gamma_b g + g' (g' = dg/dx x'). The one place the library computes h from g (the
// controllers' rows, the footstep barriers, the walk monitor's h1-h3). Throws like positionBarrier.
double positionBarrierValue(double gamma_b, double g, double g_dot);
// Writes row j of (h, Lfh, Lgh) in `terms`-like storage: h(j), Lfh(j), Lgh.row(j) = LgLfg (1 x m). eq. (20)
void setPositionBarrier(double gamma_b, double g, double Lfg, double Lf2g,
                        const ConstRowRef& LgLfg, int j, Eigen::VectorXd& h,
                        Eigen::VectorXd& Lfh, Eigen::MatrixXd& Lgh);

// Which barrier condition is enforced for a safety function h >= 0 of relative degree one.
enum class BarrierKind {
  // Reciprocal CBF, eqs. (16-17): B = 1/h,  B' = L_fB + L_gB u <= gamma / B  (equivalently h' >= -gamma h^3).
  // Requires h > 0; at a state with h <= h_floor the step uses the exponential row instead and flags it.
  Reciprocal,
  // Exponential CBF: h' >= -gamma h, written as B' <= gamma h with B := -h (valid for any sign of h).
  Exponential,
};
const char* toString(BarrierKind kind);

// Settings of one barrier row.
struct BarrierSettings {
  BarrierKind kind = BarrierKind::Exponential;
  double gamma = 1.0;     // > 0; [1/s] for Exponential, [1/(s (unit of h)^2)] for Reciprocal
  double h_floor = 1e-9;  // Reciprocal only: below this h the exponential row is used (flagged)
};

// The barrier condition at one state in the form  LfB + LgB u <= kappa, i.e. psi_0^b = LfB + LgB u* - kappa,
// psi_1^b = LgB (LgLfy)^-1 (eq. 19), and its VIOL data A_b, b_b (eq. 44): mu_b = A_b mu + b_b = B'.
// `scale` = dB/dh: -1/h^2 (Reciprocal) or -1 (Exponential), so that a bound on h' maps to B' = scale * h'.
struct BarrierRow {
  double B = 0.0;       // 1/h (Reciprocal) or -h (Exponential)
  double LfB = 0.0;
  double kappa = 0.0;   // gamma / B = gamma h in both kinds
  double scale = 0.0;   // dB/dh
  bool used_exponential_fallback = false;  // Reciprocal requested but h <= h_floor
};
// Computes B, LfB, kappa, scale from h, Lfh; L_gB = scale * L_gh (written into LgB, 1 x m, no allocation).
// eqs. (16-17) / exponential option.
BarrierRow barrierRow(const BarrierSettings& settings, double h, double Lfh,
                      const ConstRowRef& Lgh, RowRef LgB);

}  // namespace rcbf::control
