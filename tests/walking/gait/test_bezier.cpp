// Bezier polynomials: cross-checked against de Casteljau's algorithm, finite differences and exact identities.
#include "rcbf/walking/gait/bezier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using rcbf::walking::bezier;

// Independent evaluation by de Casteljau's algorithm (repeated linear interpolation).
double deCasteljau(std::vector<double> c, double s) {
  for (std::size_t n = c.size(); n > 1; --n)
    for (std::size_t k = 0; k + 1 < n; ++k) c[k] = (1 - s) * c[k] + s * c[k + 1];
  return c[0];
}

Eigen::MatrixXd sampleCoefficients(int rows, int degree) {
  Eigen::MatrixXd a(rows, degree + 1);
  for (int i = 0; i < rows; ++i)
    for (int k = 0; k <= degree; ++k) a(i, k) = std::sin(1.3 * i + 0.7 * k * k + 0.2) + 0.1 * k;
  return a;
}

TEST(Bezier, MatchesDeCasteljauForSeveralDegrees) {
  for (int M : {1, 2, 5, 6, 9}) {
    const Eigen::MatrixXd a = sampleCoefficients(4, M);
    Eigen::VectorXd b(4), db(4), ddb(4);
    for (double s : {0.0, 0.13, 0.5, 0.77, 1.0}) {
      bezier(a, s, b, db, ddb);
      for (int i = 0; i < 4; ++i) {
        std::vector<double> row(M + 1);
        for (int k = 0; k <= M; ++k) row[k] = a(i, k);
        EXPECT_NEAR(b(i), deCasteljau(row, s), 1e-13) << "M=" << M << " s=" << s;
      }
    }
  }
}

TEST(Bezier, DerivativesMatchCentralDifferences) {
  const Eigen::MatrixXd a = sampleCoefficients(4, 6);
  Eigen::VectorXd b(4), db(4), ddb(4), bp(4), dbp(4), ddbp(4), bm(4), dbm(4), ddbm(4);
  const double h = 1e-5;
  for (double s : {0.05, 0.3, 0.5, 0.91}) {
    bezier(a, s, b, db, ddb);
    bezier(a, s + h, bp, dbp, ddbp);
    bezier(a, s - h, bm, dbm, ddbm);
    EXPECT_LT(((bp - bm) / (2 * h) - db).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT(((dbp - dbm) / (2 * h) - ddb).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(Bezier, EndpointIdentities) {
  const int M = 5;
  const Eigen::MatrixXd a = sampleCoefficients(3, M);
  Eigen::VectorXd b(3), db(3), ddb(3);
  bezier(a, 0.0, b, db, ddb);
  EXPECT_LT((b - a.col(0)).norm(), 1e-15);
  EXPECT_LT((db - M * (a.col(1) - a.col(0))).norm(), 1e-13);
  EXPECT_LT((ddb - M * (M - 1) * (a.col(2) - 2 * a.col(1) + a.col(0))).norm(), 1e-12);
  bezier(a, 1.0, b, db, ddb);
  EXPECT_LT((b - a.col(M)).norm(), 1e-15);
  EXPECT_LT((db - M * (a.col(M) - a.col(M - 1))).norm(), 1e-13);
}

TEST(Bezier, ReproducesLowOrderPolynomials) {
  // alpha_k = k/M gives s; alpha_k = k(k-1)/(M(M-1)) gives s^2 (polynomial precision of the Bernstein basis).
  const int M = 6;
  Eigen::MatrixXd a(2, M + 1);
  for (int k = 0; k <= M; ++k) {
    a(0, k) = double(k) / M;
    a(1, k) = double(k * (k - 1)) / (M * (M - 1));
  }
  Eigen::VectorXd b(2), db(2), ddb(2);
  for (double s : {0.0, 0.21, 0.64, 1.0}) {
    bezier(a, s, b, db, ddb);
    EXPECT_NEAR(b(0), s, 1e-14);
    EXPECT_NEAR(db(0), 1.0, 1e-13);
    EXPECT_NEAR(ddb(0), 0.0, 1e-12);
    EXPECT_NEAR(b(1), s * s, 1e-14);
    EXPECT_NEAR(db(1), 2 * s, 1e-13);
    EXPECT_NEAR(ddb(1), 2.0, 1e-12);
  }
}

TEST(Bezier, RejectsBadDegree) {
  Eigen::VectorXd b(4), db(4), ddb(4), short_b(3);
  EXPECT_THROW(bezier(Eigen::MatrixXd::Zero(4, 1), 0.5, b, db, ddb), std::invalid_argument);
  EXPECT_THROW(bezier(Eigen::MatrixXd::Zero(4, 20), 0.5, b, db, ddb), std::invalid_argument);
  EXPECT_THROW(bezier(Eigen::MatrixXd::Zero(4, 6), 0.5, short_b, db, ddb), std::invalid_argument);
}

}  // namespace
