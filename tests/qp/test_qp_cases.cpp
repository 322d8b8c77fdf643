// Hand-solved QPs, infeasible problems with a checked certificate, and malformed input.
#include "qp_testing.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/qp/validate.hpp"
#include "rcbf/reference/alglib/qp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace rcbf::qp {
namespace {

Problem box2(const Eigen::Matrix2d& H, const Eigen::Vector2d& g) {
  Problem P;
  P.H = H;
  P.g = g;
  P.A.resize(0, 2);
  P.b.resize(0);
  P.C.resize(0, 2);
  P.l.resize(0);
  P.u.resize(0);
  return P;
}

// min 1/2 (2 x1^2 + x2^2) - 2 x1 - x2:  x = (1, 1), f = -1.5.
TEST(QpHand, Unconstrained) {
  const Problem P = box2(Eigen::Vector2d(2, 1).asDiagonal(), Eigen::Vector2d(-2, -1));
  for (const Result& r : {solve(P), reference::solveAlglib(P)}) {
    ASSERT_EQ(r.status, Status::Solved);
    EXPECT_NEAR(r.x[0], 1.0, 1e-9);
    EXPECT_NEAR(r.x[1], 1.0, 1e-9);
    EXPECT_NEAR(r.objective, -1.5, 1e-9);
  }
  EXPECT_TRUE(solve(P).active_set.empty());
}

// Same with x1 <= 0.5: x = (0.5, 1); stationarity 2*0.5 - 2 + w1 = 0 gives w1 = +1 (upper bound active).
TEST(QpHand, OneActiveBound) {
  Problem P = box2(Eigen::Vector2d(2, 1).asDiagonal(), Eigen::Vector2d(-2, -1));
  P.lb = Eigen::Vector2d(-kInf, -kInf);
  P.ub = Eigen::Vector2d(0.5, kInf);
  const Result r = solve(P);
  ASSERT_EQ(r.status, Status::Solved);
  EXPECT_NEAR(r.x[0], 0.5, 1e-12);
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  EXPECT_NEAR(r.w[0], 1.0, 1e-12);
  EXPECT_EQ(r.w[1], 0.0);
  ASSERT_EQ(r.active_set.size(), 1u);
  EXPECT_EQ(r.active_set[0], P.m() + 0);
  // The same bound written as a lower row -x1 >= -0.5: multiplier z = -1 (lower side active).
  Problem Q = box2(Eigen::Vector2d(2, 1).asDiagonal(), Eigen::Vector2d(-2, -1));
  Q.C = Eigen::RowVector2d(-1, 0);
  Q.l = Eigen::VectorXd::Constant(1, -0.5);
  Q.u = Eigen::VectorXd::Constant(1, kInf);
  const Result s = solve(Q);
  ASSERT_EQ(s.status, Status::Solved);
  EXPECT_NEAR(s.x[0], 0.5, 1e-12);
  EXPECT_NEAR(s.z[0], -1.0, 1e-12);
}

// min 1/2 |x|^2 s.t. x1 + x2 = 1:  x = (0.5, 0.5), x + y (1, 1) = 0 gives y = -0.5.
TEST(QpHand, EqualityOnly) {
  Problem P = box2(Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero());
  P.A = Eigen::RowVector2d(1, 1);
  P.b = Eigen::VectorXd::Constant(1, 1.0);
  const Result r = solve(P);
  ASSERT_EQ(r.status, Status::Solved);
  EXPECT_NEAR(r.x[0], 0.5, 1e-12);
  EXPECT_NEAR(r.x[1], 0.5, 1e-12);
  EXPECT_NEAR(r.y[0], -0.5, 1e-12);
  EXPECT_LT(r.dual_residual, 1e-14);
  EXPECT_LT(r.primal_residual, 1e-14);
  // A duplicated (dependent, consistent) equality changes nothing.
  P.A = Eigen::Matrix2d{{1, 1}, {2, 2}};
  P.b = Eigen::Vector2d(1, 2);
  const Result d = solve(P);
  ASSERT_EQ(d.status, Status::Solved);
  EXPECT_NEAR(d.x[0], 0.5, 1e-12);
  EXPECT_NEAR(d.y[0] + 2 * d.y[1], -0.5, 1e-12);
}

TEST(QpInfeasible, RandomKindsGiveCheckedCertificates) {
  using testing::Infeasible;
  Lcg rng(7);
  Solver solver;
  int count = 0;
  for (Infeasible kind : {Infeasible::OpposedRows, Infeasible::FarkasCombination, Infeasible::BoundVsRow,
                          Infeasible::InconsistentEqualities, Infeasible::EqualityVsRow})
    for (int t = 0; t < 300; ++t) {
      const int n = rng.integer(1, 20), m = rng.integer(0, 30);
      const Problem P = testing::randomInfeasible(rng, n, m, kind);
      const Result& r = solver.solve(P);
      ASSERT_EQ(r.status, Status::PrimalInfeasible) << "kind " << static_cast<int>(kind) << " t " << t;
      EXPECT_EQ(testing::checkCertificate(P, r.certificate), "") << "kind " << static_cast<int>(kind) << " t " << t;
      EXPECT_TRUE(r.x.allFinite());
      ++count;
    }
  EXPECT_EQ(count, 1500);
}

TEST(QpInfeasible, CertificateCheckerRejectsWrongCertificates) {
  // x >= 1 and x <= 0 as two rows: the valid certificate is z = (-1, 1) (lower side of row 0, upper of row 1).
  Problem P = box2(Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero());
  P.C = Eigen::Matrix2d{{1, 0}, {1, 0}};
  P.l = Eigen::Vector2d(1, -kInf);
  P.u = Eigen::Vector2d(kInf, 0);
  Eigen::VectorXd cert(4);
  cert << -1, 1, 0, 0;
  EXPECT_EQ(testing::checkCertificate(P, cert), "");
  cert << 1, -1, 0, 0;  // multipliers on the infinite sides
  EXPECT_NE(testing::checkCertificate(P, cert), "");
  cert << -1, 2, 0, 0;  // does not sum to zero
  EXPECT_NE(testing::checkCertificate(P, cert), "");
  const Result r = solve(P);
  ASSERT_EQ(r.status, Status::PrimalInfeasible);
  EXPECT_EQ(testing::checkCertificate(P, r.certificate), "");
}

TEST(QpBadInput, ClearStatusNoNan) {
  const Problem good = box2(Eigen::Matrix2d::Identity(), Eigen::Vector2d(1, 1));
  auto expectStatus = [](const Problem& P, Status s, const char* what) {
    const Result r = solve(P);
    EXPECT_EQ(r.status, s) << what;
    EXPECT_NE(std::string(r.message), "") << what;
    EXPECT_TRUE(r.x.allFinite()) << what;
    if (s == Status::InvalidInput) {
      EXPECT_EQ(reference::solveAlglib(P).status, Status::InvalidInput) << what;
    }
  };
  Problem P = good;
  P.H(0, 1) = std::nan("");
  expectStatus(P, Status::InvalidInput, "NaN in H");
  P = good;
  P.g[1] = kInf;
  expectStatus(P, Status::InvalidInput, "Inf in g");
  P = good;
  P.H.resize(3, 3);
  P.H.setIdentity();
  expectStatus(P, Status::InvalidInput, "H 3x3 for n = 2");
  P = good;
  P.C = Eigen::RowVector2d(1, 0);
  P.l = Eigen::VectorXd::Constant(1, 1.0);
  P.u = Eigen::VectorXd::Constant(1, 0.0);
  expectStatus(P, Status::InvalidInput, "l > u");
  P.u = Eigen::Vector2d(2, 2);
  expectStatus(P, Status::InvalidInput, "u of size 2 for m = 1");
  P = good;
  P.lb = Eigen::Vector2d(0, std::nan(""));
  P.ub = Eigen::Vector2d(1, 1);
  expectStatus(P, Status::InvalidInput, "NaN in lb");
  P = good;
  P.H = Eigen::Matrix2d{{1, 2}, {2, 1}};  // eigenvalues 3, -1
  expectStatus(P, Status::NonConvex, "indefinite H");
  P.H = Eigen::Matrix2d{{1, 1}, {1, 1}};  // semidefinite
  expectStatus(P, Status::NonConvex, "semidefinite H");
  P.H = Eigen::Vector2d(1, -1).asDiagonal();  // diagonal H takes the no-Cholesky path
  expectStatus(P, Status::NonConvex, "indefinite diagonal H");
  P.H = Eigen::Vector2d(2, 0).asDiagonal();
  expectStatus(P, Status::NonConvex, "semidefinite diagonal H");
  EXPECT_THROW(requireValid(Problem{}), std::invalid_argument);
}

// validate() accepts the usual input in branch-free passes and names the bad field only when they fail: on random
// problems with one entry made NaN / +inf / -inf, sides swapped or sizes wrong, and on valid ones with one-sided
// (infinite) sides, it must reject exactly what the rules of validate.hpp reject (checked here entry by entry, an
// independent reading), and both kernels must return InvalidInput exactly then, with validate()'s message.
bool validByTheRules(const Problem& P) {
  const Eigen::Index n = P.g.size(), p = P.b.size(), m = P.l.size();
  if (n < 1 || P.H.rows() != n || P.H.cols() != n || P.u.size() != m) return false;
  if (!(P.A.rows() == p && P.A.cols() == n) && !(p == 0 && P.A.size() == 0)) return false;
  if (!(P.C.rows() == m && P.C.cols() == n) && !(m == 0 && P.C.size() == 0)) return false;
  if ((P.lb.size() != 0 && P.lb.size() != n) || (P.ub.size() != 0 && P.ub.size() != n)) return false;
  for (const Eigen::MatrixXd* M : {&P.H, &P.A, &P.C})
    for (Eigen::Index k = 0; k < M->size(); ++k)
      if (!std::isfinite(M->data()[k])) return false;
  for (const Eigen::VectorXd* v : {&P.g, &P.b})
    for (Eigen::Index k = 0; k < v->size(); ++k)
      if (!std::isfinite((*v)[k])) return false;
  auto sidesOk = [](const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
    for (Eigen::Index k = 0; k < lo.size(); ++k)
      if (std::isnan(lo[k]) || lo[k] == kInf) return false;
    for (Eigen::Index k = 0; k < hi.size(); ++k)
      if (std::isnan(hi[k]) || hi[k] == -kInf) return false;
    if (lo.size() == hi.size())
      for (Eigen::Index k = 0; k < lo.size(); ++k)
        if (lo[k] > hi[k]) return false;
    return true;
  };
  return sidesOk(P.l, P.u) && sidesOk(P.lb, P.ub);
}

TEST(QpBadInput, SolveAgreesWithValidateOnCorruptedProblems) {
  Lcg rng(77);
  const double specials[] = {std::nan(""), kInf, -kInf};
  int rejected = 0, accepted = 0;
  std::vector<Solver> solvers;
  solvers.emplace_back(Kernel::Generic);
  if (kernelAvailable(Kernel::Avx2Fma)) solvers.emplace_back(Kernel::Avx2Fma);
  for (int t = 0; t < 3000; ++t) {
    const int n = rng.integer(1, 12), m = rng.integer(0, 14);
    Problem P = testing::randomKkt(rng, n, m, 4.0).P;
    if (P.lb.size() == 0 && rng.uniform() < 0.3) {
      P.lb = Eigen::VectorXd::Constant(n, -1e3);
      P.ub = Eigen::VectorXd::Constant(n, 1e3);
    }
    if (rng.uniform() < 0.2 && P.ub.size()) P.ub.resize(0);  // lower bounds only
    const int kind = rng.integer(0, 11);
    const double bad = specials[rng.integer(0, 2)];
    auto pick = [&](double* a, Eigen::Index size) {
      if (size > 0) a[rng.integer(0, static_cast<int>(size) - 1)] = bad;
    };
    switch (kind) {
      case 0: pick(P.H.data(), P.H.size()); break;
      case 1: pick(P.g.data(), P.g.size()); break;
      case 2: pick(P.A.data(), P.A.size()); break;
      case 3: pick(P.b.data(), P.b.size()); break;
      case 4: pick(P.C.data(), P.C.size()); break;
      case 5: pick(P.l.data(), P.l.size()); break;
      case 6: pick(P.u.data(), P.u.size()); break;
      case 7: pick(P.lb.data(), P.lb.size()); break;
      case 8: pick(P.ub.data(), P.ub.size()); break;
      case 9:  // sides swapped
        if (m > 0) {
          const int i = rng.integer(0, m - 1);
          P.l[i] = 1.0;
          P.u[i] = 0.5;
        }
        break;
      case 10: P.u.resize(m + 1); break;  // wrong size
      default: break;                     // unchanged (one-sided rows and bounds stay valid)
    }
    const char* expected = validate(P);
    (expected ? rejected : accepted)++;
    EXPECT_EQ(expected == nullptr, validByTheRules(P)) << "problem " << t << ", kind " << kind << ": "
                                                       << (expected ? expected : "accepted");
    for (Solver& s : solvers) {
      const Result& r = s.solve(P);
      SCOPED_TRACE(std::string("problem ") + std::to_string(t) + ", kind " + std::to_string(kind) + ", kernel " +
                   toString(s.kernel()));
      if (expected) {
        ASSERT_EQ(r.status, Status::InvalidInput);
        EXPECT_EQ(r.message, std::string(expected));
      } else {
        ASSERT_NE(r.status, Status::InvalidInput) << r.message;
      }
    }
  }
  // Both branches were exercised (NaN / inf in an empty array or a value that stays valid do not reject).
  EXPECT_GT(rejected, 1500);
  EXPECT_GT(accepted, 400);
}

TEST(QpBadInput, MaxIterationsReported) {
  Lcg rng(3);
  const testing::Constructed c = testing::randomKkt(rng, 10, 40);
  Settings s;
  s.max_iterations = 1;
  const Result r = solve(c.P, s);
  if (c.strongly_active > 1) {
    EXPECT_EQ(r.status, Status::MaxIterations);
  }
  EXPECT_TRUE(r.x.allFinite());
}

// The diagonal-H fast path (no Cholesky) against the dense path: the same problem with one off-diagonal entry
// of 1e-300 (numerically the same H) must give the same x, and both must satisfy the KKT conditions.
TEST(QpHand, DiagonalFastPathMatchesDensePath) {
  Lcg rng(11);
  for (int k = 0; k < 200; ++k) {
    const int n = rng.integer(2, 12);
    testing::Constructed c = testing::randomKkt(rng, n, rng.integer(0, 2 * n), 4.0);  // cond(H) <= 1e4
    c.P.H = Eigen::MatrixXd(c.P.H.diagonal().asDiagonal());
    Problem dense = c.P;
    dense.H(1, 0) = dense.H(0, 1) = 1e-300;
    const Result a = solve(c.P), b = solve(dense);
    ASSERT_EQ(a.status, Status::Solved);
    ASSERT_EQ(b.status, Status::Solved);
    EXPECT_LE((a.x - b.x).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, b.x.cwiseAbs().maxCoeff()));
    EXPECT_LE(testing::kkt(c.P, a).worst(), 1e-9);
  }
}

// fuzz_qp (corpus/qp/multiplier-overflow): b = 1e300 against rows of entries 7000 drives x to ~4e299 and an
// equality multiplier to inf. Not Solved: Inaccurate, with its message.
TEST(QpExtreme, AMultiplierBeyondTheDoublesIsInaccurateNotSolved) {
  Problem P;
  P.H = Eigen::Matrix4d{{1, -3.9375, -6.5, -8},
                        {-3.9375, 49.2890625, 72.09375, -40656},
                        {-6.5, 72.09375, 49000106.25, 48944052},
                        {-8, -40656, 48944052, 98000128}};
  P.g = Eigen::Vector4d(7000, -5, 7000, 7000);
  P.A = Eigen::Matrix<double, 2, 4>{{7000, 7000, -2.375, -2.5}, {-2.5, -8, -8, -8}};
  P.b = Eigen::Vector2d(-5.6875, 1e300);
  P.C = Eigen::Matrix<double, 2, 4>{{7000, 7000, -8, 7000}, {-8, 7000, 7000, 7000}};
  P.l = Eigen::Vector2d(-0.875, 0);
  P.u = Eigen::Vector2d(0, 0);
  for (const Kernel k : {Kernel::Generic, Kernel::Avx2Fma}) {
    if (!kernelAvailable(k)) continue;
    Solver s(k);
    const Result& r = s.solve(P);
    EXPECT_EQ(r.status, Status::Inaccurate) << toString(k);
    EXPECT_STREQ(toString(r.status), "inaccurate");
    EXPECT_NE(std::string(r.message).find("not finite"), std::string::npos);
  }
}

// A row of subnormal entries (fuzz_qp, corpus/qp/subnormal-row: 2.8e-313) needs a scaling power beyond 2^1023:
// applied with ldexp it is exact. Its multiplier, 0.5 / 2.8e-313, is beyond the doubles: Inaccurate, with x right.
// A side that the scaling would overflow (1e300 on such a row) keeps the problem unscaled. None is InvalidInput:
// the problems given are valid.
TEST(QpExtreme, SubnormalRowsAreScaledWithoutOverflowingTheFactor) {
  for (const double tiny : {1e-300, 2.8e-313}) {
    Problem P = box2(Eigen::Matrix2d::Identity(), Eigen::Vector2d(-1, -1));  // x = (1, 1) unconstrained
    P.C = Eigen::RowVector2d(tiny, tiny);
    P.l = Eigen::VectorXd::Constant(1, -kInf);
    P.u = Eigen::VectorXd::Constant(1, tiny);  // x1 + x2 <= 1: x = (0.5, 0.5), z = 0.5 / tiny
    const Result r = solve(P);
    ASSERT_EQ(r.status, tiny > 1e-308 ? Status::Solved : Status::Inaccurate) << tiny;
    EXPECT_NEAR(r.x[0], 0.5, 1e-12) << tiny;
    EXPECT_NEAR(r.x[1], 0.5, 1e-12) << tiny;
    if (r.status == Status::Solved) {
      EXPECT_NEAR(r.z[0] * tiny, 0.5, 1e-12);
    }
    P.u[0] = 1e300;  // x1 + x2 <= 1e300 / tiny: inactive (the scaled side overflows for the subnormal row)
    const Result q = solve(P);
    ASSERT_EQ(q.status, Status::Solved) << tiny;
    EXPECT_NEAR(q.x[0], 1.0, 1e-12) << tiny;
    P.u[0] = kInf;
    P.l[0] = 1e300;  // x1 + x2 >= 1e300 / tiny: beyond every double
    EXPECT_EQ(solve(P).status, Status::Inaccurate) << tiny;
    EXPECT_NE(std::string(solve(P).message).find("beyond the doubles"), std::string::npos) << tiny;
  }
}

// Only H's lower triangle is read: garbage above the diagonal changes neither x nor the objective or residuals.
TEST(QpHand, OnlyTheLowerTriangleOfHIsRead) {
  Lcg rng(13);
  for (int k = 0; k < 50; ++k) {
    const int n = rng.integer(2, 10);
    const testing::Constructed c = testing::randomKkt(rng, n, rng.integer(0, 2 * n), 6.0);
    Problem U = c.P;
    for (int j = 1; j < n; ++j)
      for (int i = 0; i < j; ++i) U.H(i, j) = 1e3 * rng.normal();
    const Result a = solve(c.P), b = solve(U);
    ASSERT_EQ(a.status, Status::Solved);
    ASSERT_EQ(b.status, Status::Solved);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.objective, b.objective);
    EXPECT_EQ(a.dual_residual, b.dual_residual);
    EXPECT_LE(testing::kkt(c.P, b).worst(), 1e-9);
  }
}

// Rows whose sum of squares leaves the normal doubles (entries beyond ~1e154 overflow it, below ~1e-154 underflow
// it): the feasibility threshold tol * (||row|| + |bound|) must stay finite and the solution must be the one of the
// same row scaled to 1. fuzz_qp found the first case reported Solved at x = 0 (the row norm was inf).
TEST(QpExtreme, HugeAndTinyRowsKeepTheirFeasibilityTest) {
  for (const double s : {1e300, 1e200, 1e-200, 1e-300}) {
    // fuzz/corpus/qp/solved-infeasible-1e300-row: 0 <= x <= 0 and a'x = b with b != 0.
    Problem E;
    E.H = Eigen::Matrix4d::Identity();
    E.g = Eigen::Vector4d::Zero();
    E.A = Eigen::RowVector4d(-2.5, s, s, s);
    E.b = Eigen::VectorXd::Constant(1, s);
    E.C.resize(0, 4);
    E.l.resize(0);
    E.u.resize(0);
    E.lb = Eigen::Vector4d::Zero();
    E.ub = Eigen::Vector4d::Zero();
    const Result e = solve(E);
    // Tiny s: the residual |b| = s is within the tolerance 1e-10 (||a|| + |b|) of a row of norm 2.5: Solved.
    EXPECT_EQ(e.status, s > 1.0 ? Status::PrimalInfeasible : Status::Solved) << "equality row scaled by " << s;
    if (s > 1.0) {
      EXPECT_EQ(testing::checkCertificate(E, e.certificate), "");
    }
    // min 1/2 |x|^2 s.t. s x1 + s x2 >= s: x = (0.5, 0.5) as for s = 1; with x <= 0 as well: infeasible.
    Problem P = box2(Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero());
    P.C = Eigen::RowVector2d(s, s);
    P.l = Eigen::VectorXd::Constant(1, s);
    P.u = Eigen::VectorXd::Constant(1, kInf);
    const Result r = solve(P);
    ASSERT_EQ(r.status, Status::Solved) << "row scaled by " << s;
    EXPECT_NEAR(r.x[0], 0.5, 1e-12) << "row scaled by " << s;
    EXPECT_NEAR(r.x[1], 0.5, 1e-12) << "row scaled by " << s;
    EXPECT_NEAR(r.z[0] * s, -0.5, 1e-12) << "row scaled by " << s;  // the multiplier of P's row, not of a copy
    EXPECT_LE(testing::kkt(P, r).worst(), 1e-9) << "row scaled by " << s;
    P.ub = Eigen::Vector2d::Zero();
    const Result q = solve(P);
    EXPECT_EQ(q.status, Status::PrimalInfeasible) << "row and bounds scaled by " << s;
    // The checker weighs entries against the largest one, so it is run on the unit row (the row's entry times s):
    // valid there exactly when the certificate of the scaled row is.
    Problem U = P;
    U.C = Eigen::RowVector2d(1, 1);
    U.l[0] = 1.0;
    Eigen::VectorXd cert = q.certificate;
    cert[0] *= s;
    EXPECT_EQ(testing::checkCertificate(U, cert), "") << "row and bounds scaled by " << s;
    // The objective scaled instead (H = s I, a unit row): the same x, the multiplier scaled by s.
    Problem O = box2(s * Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero());
    O.C = Eigen::RowVector2d(1, 1);
    O.l = Eigen::VectorXd::Constant(1, 1.0);
    O.u = Eigen::VectorXd::Constant(1, kInf);
    const Result o = solve(O);
    ASSERT_EQ(o.status, Status::Solved) << "H scaled by " << s;
    EXPECT_NEAR(o.x[0], 0.5, 1e-12) << "H scaled by " << s;
    EXPECT_NEAR(o.z[0] / s, -0.5, 1e-12) << "H scaled by " << s;
    EXPECT_NEAR(o.objective / s, 0.25, 1e-12) << "H scaled by " << s;
  }
}

}  // namespace
}  // namespace rcbf::qp
