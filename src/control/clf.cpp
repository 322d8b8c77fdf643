#include "rcbf/control/clf.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::control {
namespace {

double careResidual(const Eigen::MatrixXd& F, const Eigen::MatrixXd& S, const Eigen::MatrixXd& Q,
                    const Eigen::MatrixXd& P) {
  return (F.transpose() * P + P * F - P * S * P + Q).cwiseAbs().maxCoeff();
}

// X solving A'X + XA + C = 0 (A Hurwitz), via the Kronecker form (I (x) A' + A' (x) I) vec X = -vec C.
Eigen::MatrixXd lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
  const Eigen::MatrixXd At = A.transpose();
  for (Eigen::Index j = 0; j < n; ++j) {
    K.block(j * n, j * n, n, n) += At;                                  // (I (x) A') : X A-part on column j
    for (Eigen::Index i = 0; i < n; ++i) K.block(j * n, i * n, n, n).diagonal().array() += A(i, j);  // (A' (x) I)
  }
  const Eigen::VectorXd c = Eigen::Map<const Eigen::VectorXd>(C.data(), n * n);
  const Eigen::VectorXd x = K.fullPivLu().solve(-c);
  Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
  return 0.5 * (X + X.transpose());
}

}  // namespace

CareResult solveCare(const Eigen::MatrixXd& F, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q) {
  const Eigen::Index n = F.rows();
  if (n == 0 || F.cols() != n) throw std::invalid_argument("solveCare: F must be square and non-empty");
  if (G.rows() != n) throw std::invalid_argument("solveCare: G must have " + std::to_string(n) + " rows");
  if (Q.rows() != n || Q.cols() != n) throw std::invalid_argument("solveCare: Q must be " + std::to_string(n) + " x " + std::to_string(n));
  if (!F.allFinite() || !G.allFinite() || !Q.allFinite()) throw std::invalid_argument("solveCare: non-finite data");
  if ((Q - Q.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + Q.cwiseAbs().maxCoeff()))
    throw std::invalid_argument("solveCare: Q must be symmetric");
  if (Q.selfadjointView<Eigen::Lower>().llt().info() != Eigen::Success)
    throw std::invalid_argument("solveCare: Q must be positive definite");
  const Eigen::MatrixXd S = G * G.transpose();

  // Initial solution: the matrix sign function of the Hamiltonian H = [F, -S; -Q, -F'] (scaled Newton
  // iteration); the stable invariant subspace is ker(sign(H) + I), spanned by [I; P].
  Eigen::MatrixXd H(2 * n, 2 * n);
  H << F, -S, -Q, -F.transpose();
  Eigen::MatrixXd Z = H;
  for (int it = 0; it < 100; ++it) {
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
    const double det = std::abs(lu.determinant());
    if (!(det > 0.0) || !std::isfinite(det))
      throw std::invalid_argument("solveCare: the Hamiltonian has eigenvalues on the imaginary axis ((F, G) not stabilisable or (F, Q) not detectable)");
    const double c = std::pow(det, -1.0 / static_cast<double>(2 * n));
    const Eigen::MatrixXd Zn = 0.5 * (c * Z + lu.inverse() / c);
    const double change = (Zn - Z).cwiseAbs().maxCoeff() / (1.0 + Zn.cwiseAbs().maxCoeff());
    Z = Zn;
    if (change < 1e-14) break;
  }
  Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + Eigen::MatrixXd::Identity(n, n);
  rhs << Z.topLeftCorner(n, n) + Eigen::MatrixXd::Identity(n, n), Z.bottomLeftCorner(n, n);
  Eigen::MatrixXd P = lhs.colPivHouseholderQr().solve(-rhs);
  P = 0.5 * (P + P.transpose());

  // Newton-Kleinman refinement: (F - S P_k)' P_{k+1} + P_{k+1} (F - S P_k) + Q + P_k S P_k = 0.
  CareResult out;
  double res = careResidual(F, S, Q, P);
  for (int it = 0; it < 50 && res > 1e-14 * (1.0 + P.cwiseAbs().maxCoeff()); ++it) {
    const Eigen::MatrixXd Ak = F - S * P;
    const Eigen::MatrixXd Pn = lyapunov(Ak, Q + P * S * P);
    const double rn = careResidual(F, S, Q, Pn);
    ++out.newton_iterations;
    if (!(rn < res)) break;
    P = Pn;
    res = rn;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(P);
  if (!P.allFinite() || eig.eigenvalues().minCoeff() <= 0.0)
    throw std::invalid_argument("solveCare: no positive definite stabilising solution found");
  const Eigen::VectorXcd closed = (F - S * P).eigenvalues();
  if (closed.real().maxCoeff() >= 0.0)
    throw std::invalid_argument("solveCare: solution is not stabilising ((F, G) not stabilisable)");
  out.P = P;
  out.residual = res;
  return out;
}

Eigen::MatrixXd transverseF(int m) {
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  F.topRightCorner(m, m).setIdentity();
  return F;
}

Eigen::MatrixXd transverseG(int m) {
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(2 * m, m);
  G.bottomRows(m).setIdentity();
  return G;
}

ResClf makeResClf(int m, double eps, const Eigen::MatrixXd& Q_in) {
  if (m < 1) throw std::invalid_argument("makeResClf: m = " + std::to_string(m) + ", expected >= 1");
  if (!(eps > 0.0 && eps < 1.0))
    throw std::invalid_argument("ControllerSettings.eps = " + std::to_string(eps) + ", expected in (0, 1) (eq. 7)");
  const Eigen::MatrixXd Q = Q_in.size() == 0 ? Eigen::MatrixXd::Identity(2 * m, 2 * m) : Q_in;
  if (Q.rows() != 2 * m || Q.cols() != 2 * m)
    throw std::invalid_argument("ControllerSettings.Q: " + std::to_string(Q.rows()) + " x " + std::to_string(Q.cols()) +
                                ", expected " + std::to_string(2 * m) + " x " + std::to_string(2 * m));
  const CareResult care = solveCare(transverseF(m), transverseG(m), Q);
  ResClf clf;
  clf.m = m;
  clf.eps = eps;
  clf.P = care.P;
  clf.care_residual = care.residual;
  Eigen::VectorXd scale = Eigen::VectorXd::Ones(2 * m);
  scale.head(m).setConstant(1.0 / eps);
  clf.P_eps = scale.asDiagonal() * care.P * scale.asDiagonal();  // eq. (9)
  const Eigen::VectorXd lp = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(care.P).eigenvalues();
  const Eigen::VectorXd lq = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q).eigenvalues();
  clf.c1 = lp.minCoeff();
  clf.c2 = lp.maxCoeff();
  clf.c3 = lq.minCoeff() / lp.maxCoeff();
  return clf;
}

void evaluateClf(const ResClf& clf, const Eigen::Ref<const Eigen::VectorXd>& eta, double dH_max, ClfTerms& out) {
  const int m = clf.m;
  if (eta.size() != 2 * m)
    throw std::invalid_argument("evaluateClf: eta has " + std::to_string(eta.size()) + " entries, expected " + std::to_string(2 * m));
  if (out.LgV.size() != m) out.LgV.resize(m);
  // V = eta' P_eps eta (9);  LfV = eta'(F'P_eps + P_eps F) eta = 2 (P_eps eta)_top . y';  LgV = 2 (P_eps eta)_bottom' (11).
  double V = 0.0, LfV = 0.0;
  for (int i = 0; i < 2 * m; ++i) {
    const double pe = clf.P_eps.col(i).dot(eta);  // (P_eps eta)_i, P_eps symmetric
    V += eta(i) * pe;
    if (i < m) LfV += 2.0 * pe * eta(m + i);
    else out.LgV(i - m) = 2.0 * pe;
  }
  out.V = V;
  out.LfV = LfV;
  out.psi0 = LfV + clf.c3 / clf.eps * V;              // eq. (14)
  out.psi0_max = out.psi0 + out.LgV.norm() * dH_max;  // eq. (41): max over |dH| <= dH_max of 2 eta'P_eps [0; dH]
}

}  // namespace rcbf::control
