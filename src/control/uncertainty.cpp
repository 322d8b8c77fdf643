#include "rcbf/control/uncertainty.hpp"

#include "rcbf/control/io_linearization.hpp"

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rcbf::control {
namespace {

void checkVector(const char* field, const Eigen::VectorXd& v, int n) {
  if (v.size() != n)
    throw std::invalid_argument(std::string("UncertaintyBounds.") + field + ": size " + std::to_string(v.size()) +
                                ", expected " + std::to_string(n));
  for (int i = 0; i < n; ++i)
    if (!(v(i) >= 0.0) || !std::isfinite(v(i)))
      throw std::invalid_argument(std::string("UncertaintyBounds.") + field + "[" + std::to_string(i) +
                                  "] = " + std::to_string(v(i)) + ", expected finite and >= 0");
}

void checkScalar(const char* field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("UncertaintyBounds.") + field + " = " + std::to_string(v) +
                                ", expected finite and >= 0");
}

// max over u in [u_min, u_max] of |c (u - u_star)|; +inf without a box unless c == 0.
double boxMax(const Eigen::RowVectorXd& c, const Eigen::VectorXd& u_star, const Eigen::VectorXd& u_min,
              const Eigen::VectorXd& u_max) {
  if (u_min.size() == 0) return c.isZero(0.0) ? 0.0 : std::numeric_limits<double>::infinity();
  double hi = 0.0, lo = 0.0;
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    if (c(i) == 0.0) continue;
    const double a = c(i) * (u_min(i) - u_star(i)), b = c(i) * (u_max(i) - u_star(i));
    hi += std::max(a, b);
    lo += std::min(a, b);
  }
  return std::max(hi, -lo);
}

// The VIOL split of one row (see the header): nominal rate a mu + b, true rate a_t mu + b_t, in u-space
// a = c_n L^-1, a_t = c_t L^-1. Writes |d2| and the bound on |d1|.
void splitRow(const Eigen::RowVectorXd& c_n, double f_n, const Eigen::RowVectorXd& c_t, double f_t,
              const IoLinearization& io, const Eigen::VectorXd& u_min, const Eigen::VectorXd& u_max, double& d1,
              double& d2) {
  const Eigen::RowVectorXd a = c_n * io.LgLfy_inv;
  const Eigen::RowVectorXd a_t = c_t * io.LgLfy_inv;
  const double b = f_n + c_n.dot(io.u_star);
  const double b_t = f_t + c_t.dot(io.u_star);
  const double aa = a.squaredNorm();
  const double delta2 = aa > 0.0 ? a_t.dot(a) / aa - 1.0 : 0.0;  // projection of a_t on a
  const Eigen::RowVectorXd r_u = c_t - (1.0 + delta2) * c_n;      // r mu = r_u (u - u*)
  d2 = std::abs(delta2);
  d1 = std::abs(b_t - (1.0 + delta2) * b) + boxMax(r_u, io.u_star, u_min, u_max);
}

}  // namespace

UncertaintyBounds UncertaintyBounds::zero(const Dimensions& dims) {
  UncertaintyBounds b;
  b.barrier_delta1.setZero(dims.n_barriers);
  b.barrier_delta2.setZero(dims.n_barriers);
  b.constraint_delta1.setZero(dims.n_constraints);
  b.constraint_delta2.setZero(dims.n_constraints);
  return b;
}

void UncertaintyBounds::validate(const Dimensions& dims) const {
  checkScalar("delta_H_max", delta_H_max);
  checkScalar("delta_G_max", delta_G_max);
  checkScalar("margin", margin);
  checkVector("barrier_delta1", barrier_delta1, dims.n_barriers);
  checkVector("barrier_delta2", barrier_delta2, dims.n_barriers);
  checkVector("constraint_delta1", constraint_delta1, dims.n_constraints);
  checkVector("constraint_delta2", constraint_delta2, dims.n_constraints);
}

PointUncertainty pointUncertainty(const AffineTerms& nom, const AffineTerms& tru, const Dimensions& dims,
                                  const Eigen::VectorXd& u_min, const Eigen::VectorXd& u_max) {
  nom.validate(dims);
  tru.validate(dims);
  const int m = dims.n_outputs;
  if (u_min.size() != u_max.size() || (u_min.size() != 0 && u_min.size() != m))
    throw std::invalid_argument("pointUncertainty: u_min / u_max must both be empty or of size " + std::to_string(m));
  const double tol = 1e-9;
  auto sameFunction = [&](const char* f, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    if ((a - b).cwiseAbs().maxCoeff() > tol * (1.0 + a.cwiseAbs().maxCoeff()))
      throw std::invalid_argument(std::string("pointUncertainty: ") + f +
                                  " differs between the nominal and the true model (it must be a function of the state only)");
  };
  if (m > 0) {
    sameFunction("y", nom.y, tru.y);
    sameFunction("dy", nom.dy, tru.dy);
  }
  if (dims.n_barriers > 0) sameFunction("h", nom.h, tru.h);

  IoLinearization io(m);
  io.compute(nom.LgLfy, nom.Lf2y);
  PointUncertainty out;
  // eq. (24): D1 = Lf2y_t - L_t L^-1 Lf2y = Lf2y_t + L_t u*,  D2 = L_t L^-1 - I.
  out.delta1 = tru.Lf2y + tru.LgLfy * io.u_star;
  out.delta2 = tru.LgLfy * io.LgLfy_inv - Eigen::MatrixXd::Identity(m, m);
  out.barrier_delta1.resize(dims.n_barriers);
  out.barrier_delta2.resize(dims.n_barriers);
  for (int j = 0; j < dims.n_barriers; ++j)
    splitRow(nom.Lgh.row(j), nom.Lfh(j), tru.Lgh.row(j), tru.Lfh(j), io, u_min, u_max, out.barrier_delta1(j),
             out.barrier_delta2(j));
  out.constraint_delta1.resize(dims.n_constraints);
  out.constraint_delta2.resize(dims.n_constraints);
  for (int i = 0; i < dims.n_constraints; ++i)  // row value c = Acu u - bcu
    splitRow(nom.Acu.row(i), -nom.bcu(i), tru.Acu.row(i), -tru.bcu(i), io, u_min, u_max, out.constraint_delta1(i),
             out.constraint_delta2(i));
  return out;
}

UncertaintyEstimate estimateUncertainty(const AffineSystem& nominal, const std::vector<const AffineSystem*>& truths,
                                        const std::vector<Eigen::VectorXd>& states, const EstimatorSettings& s) {
  if (truths.empty()) throw std::invalid_argument("estimateUncertainty: no true models given");
  if (states.empty()) throw std::invalid_argument("estimateUncertainty: no states given");
  if (!(s.margin >= 1.0) || !std::isfinite(s.margin))
    throw std::invalid_argument("EstimatorSettings.margin = " + std::to_string(s.margin) + ", expected >= 1");
  const Dimensions dims = nominal.dimensions();
  validate(dims);
  for (std::size_t t = 0; t < truths.size(); ++t) {
    if (truths[t] == nullptr) throw std::invalid_argument("estimateUncertainty: true model " + std::to_string(t) + " is null");
    const Dimensions d = truths[t]->dimensions();
    if (d.n_state != dims.n_state || d.n_outputs != dims.n_outputs || d.n_inputs != dims.n_inputs ||
        d.n_barriers != dims.n_barriers || d.n_constraints != dims.n_constraints)
      throw std::invalid_argument("estimateUncertainty: true model " + std::to_string(t) +
                                  " has different dimensions from the nominal model");
  }
  UncertaintyEstimate est;
  est.raw = UncertaintyBounds::zero(dims);
  AffineTerms nom(dims), tru(dims);
  for (std::size_t k = 0; k < states.size(); ++k) {
    const Eigen::VectorXd& x = states[k];
    if (x.size() != dims.n_state)
      throw std::invalid_argument("estimateUncertainty: state " + std::to_string(k) + " has " + std::to_string(x.size()) +
                                  " entries, expected " + std::to_string(dims.n_state));
    if (!x.allFinite()) throw std::invalid_argument("estimateUncertainty: state " + std::to_string(k) + " is not finite");
    nominal.evaluate(x, nom);
    for (const AffineSystem* truth : truths) {
      truth->evaluate(x, tru);
      const PointUncertainty pu = pointUncertainty(nom, tru, dims, s.u_min, s.u_max);
      UncertaintyBounds& r = est.raw;
      r.delta_H_max = std::max(r.delta_H_max, pu.delta1.norm());
      r.delta_G_max = std::max(r.delta_G_max, Eigen::JacobiSVD<Eigen::MatrixXd>(pu.delta2).singularValues()(0));
      r.barrier_delta1 = r.barrier_delta1.cwiseMax(pu.barrier_delta1);
      r.barrier_delta2 = r.barrier_delta2.cwiseMax(pu.barrier_delta2);
      r.constraint_delta1 = r.constraint_delta1.cwiseMax(pu.constraint_delta1);
      r.constraint_delta2 = r.constraint_delta2.cwiseMax(pu.constraint_delta2);
    }
  }
  est.n_states = static_cast<int>(states.size());
  est.n_models = static_cast<int>(truths.size());
  est.bounds = est.raw;
  est.bounds.margin = s.margin;
  est.bounds.delta_H_max *= s.margin;
  est.bounds.delta_G_max *= s.margin;
  est.bounds.barrier_delta1 *= s.margin;
  est.bounds.barrier_delta2 *= s.margin;
  est.bounds.constraint_delta1 *= s.margin;
  est.bounds.constraint_delta2 *= s.margin;
  return est;
}

}  // namespace rcbf::control
