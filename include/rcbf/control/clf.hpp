#pragma once
// Rapidly exponentially stabilising CLF (RES-CLF) of the transverse dynamics eta' = F eta + G mu, eqs. (6-11).
#include <Eigen/Dense>

namespace rcbf::control {

// Continuous algebraic Riccati equation  F'P + PF - P G G' P + Q = 0  (R = I), solved by the ordered real Schur
// form of the Hamiltonian [F, -GG'; -Q, -F'] followed by Newton-Kleinman refinement.
struct CareResult {
  Eigen::MatrixXd P;       // symmetric positive definite stabilising solution
  double residual = 0.0;   // max |F'P + PF - PGG'P + Q| (absolute, elementwise)
  int newton_iterations = 0;
};
// Throws std::invalid_argument on size mismatch, non-symmetric or non-positive-definite Q, or if (F, G) is not
// stabilisable (no stabilising solution found).
CareResult solveCare(const Eigen::MatrixXd& F, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q);

// F = [0 I; 0 0], G = [0; I] for m outputs, eq. (6).
Eigen::MatrixXd transverseF(int m);
Eigen::MatrixXd transverseG(int m);

// RES-CLF data for m outputs, eqs. (7-9):
//   V_eps(eta) = eta' P_eps eta,  P_eps = diag(I/eps, I) P diag(I/eps, I),  c3 = lambda_min(Q) / lambda_max(P),
//   c1 = lambda_min(P), c2 = lambda_max(P) so that  c1 |eta|^2 <= V_eps <= c2/eps^2 |eta|^2  for 0 < eps < 1.
struct ResClf {
  int m = 0;
  double eps = 0.0;
  Eigen::MatrixXd P;      // 2m x 2m, CARE solution
  Eigen::MatrixXd P_eps;  // 2m x 2m, eq. (9)
  double c1 = 0.0, c2 = 0.0, c3 = 0.0;
  double care_residual = 0.0;
};
// eps in (0, 1) and Q (2m x 2m, symmetric positive definite; empty = identity), else std::invalid_argument.
ResClf makeResClf(int m, double eps, const Eigen::MatrixXd& Q = Eigen::MatrixXd());

// The CLF terms at eta = [y; y'] (length 2m), eqs. (10-11, 14):
//   V = eta' P_eps eta,  LfV = eta' (F'P_eps + P_eps F) eta,  LgV = 2 eta' P_eps G (1 x m),
//   psi0 = LfV + c3/eps V,  psi1 = LgV;  the CLF row of (13)/(18) is  psi0 + psi1 mu <= d.
// The robust CLF of eqs. (40-41):  psi0_max = psi0 + 2 |G' P_eps eta|_2 dH_max  (the worst case of 2 eta'P_eps dH
// over |dH| <= dH_max; equals max(psi0^p, psi0^n) of eq. (41) for m = 1), psi1^p,n = (1 +- dG_max) LgV.
struct ClfTerms {
  double V = 0.0;
  double LfV = 0.0;
  Eigen::RowVectorXd LgV;  // 1 x m
  double psi0 = 0.0;
  double psi0_max = 0.0;   // eq. (41); equals psi0 when dH_max = 0
};
// Writes into `out` (resized once by the caller to m; no allocation when sizes match).
void evaluateClf(const ResClf& clf, const Eigen::Ref<const Eigen::VectorXd>& eta, double dH_max, ClfTerms& out);

}  // namespace rcbf::control
