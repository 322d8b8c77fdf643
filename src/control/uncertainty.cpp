#include "rcbf/control/uncertainty.hpp"

#include "rcbf/control/io_linearization.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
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

// One data object for the nominal model and each true model (checkFamily first: no null truths).
struct FamilyData {
  std::unique_ptr<SystemData> nominal;
  std::vector<std::unique_ptr<SystemData>> truths;
  FamilyData(const AffineSystem& nom, const std::vector<const AffineSystem*>& tru) : nominal(nom.createData()) {
    truths.reserve(tru.size());
    for (const AffineSystem* t : tru) truths.push_back(t->createData());
  }
};

Dimensions checkFamily(const char* who, const AffineSystem& nominal, const std::vector<const AffineSystem*>& truths) {
  if (truths.empty()) throw std::invalid_argument(std::string(who) + ": no true models given");
  const Dimensions dims = nominal.dimensions();
  validate(dims);
  for (std::size_t t = 0; t < truths.size(); ++t) {
    if (truths[t] == nullptr)
      throw std::invalid_argument(std::string(who) + ": true model " + std::to_string(t) + " is null");
    const Dimensions d = truths[t]->dimensions();
    if (d.n_state != dims.n_state || d.n_outputs != dims.n_outputs || d.n_inputs != dims.n_inputs ||
        d.n_barriers != dims.n_barriers || d.n_constraints != dims.n_constraints)
      throw std::invalid_argument(std::string(who) + ": true model " + std::to_string(t) +
                                  " has different dimensions from the nominal model");
  }
  return dims;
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

UncertaintyBounds scaled(UncertaintyBounds b, double margin) {
  b.margin = margin;
  b.delta_H_max *= margin;
  b.delta_G_max *= margin;
  b.barrier_delta1 *= margin;
  b.barrier_delta2 *= margin;
  b.constraint_delta1 *= margin;
  b.constraint_delta2 *= margin;
  return b;
}

namespace {

// y, dy and h are functions of the state: the two models must agree on them at the same x.
void checkSameState(const AffineTerms& nom, const AffineTerms& tru, const Dimensions& dims) {
  const double tol = 1e-9;
  auto sameFunction = [&](const char* f, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    if ((a - b).cwiseAbs().maxCoeff() > tol * (1.0 + a.cwiseAbs().maxCoeff()))
      throw std::invalid_argument(std::string("pointUncertainty: ") + f +
                                  " differs between the nominal and the true model (it must be a function of the state only)");
  };
  if (dims.n_outputs > 0) {
    sameFunction("y", nom.y, tru.y);
    sameFunction("dy", nom.dy, tru.dy);
  }
  if (dims.n_barriers > 0) sameFunction("h", nom.h, tru.h);
}

// eq. (24): D1 = Lf2y_t - L_t L^-1 Lf2y = Lf2y_t + L_t u*,  D2 = L_t L^-1 - I  (io: the nominal linearisation).
void outputUncertainty(const AffineTerms& tru, const IoLinearization& io, int m, Eigen::VectorXd& delta1,
                       Eigen::MatrixXd& delta2) {
  delta1 = tru.Lf2y + tru.LgLfy * io.u_star;
  delta2 = tru.LgLfy * io.LgLfy_inv - Eigen::MatrixXd::Identity(m, m);
}

}  // namespace

PointUncertainty pointUncertainty(const AffineTerms& nom, const AffineTerms& tru, const Dimensions& dims,
                                  const Eigen::VectorXd& u_min, const Eigen::VectorXd& u_max) {
  nom.validate(dims);
  tru.validate(dims);
  const int m = dims.n_outputs;
  if (u_min.size() != u_max.size() || (u_min.size() != 0 && u_min.size() != m))
    throw std::invalid_argument("pointUncertainty: u_min / u_max must both be empty or of size " + std::to_string(m));
  checkSameState(nom, tru, dims);
  IoLinearization io(m);
  io.compute(nom.LgLfy, nom.Lf2y);
  PointUncertainty out;
  outputUncertainty(tru, io, m, out.delta1, out.delta2);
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
  const Dimensions dims = checkFamily("estimateUncertainty", nominal, truths);
  UncertaintyEstimate est;
  est.raw = UncertaintyBounds::zero(dims);
  AffineTerms nom(dims), tru(dims);
  const FamilyData data(nominal, truths);
  for (std::size_t k = 0; k < states.size(); ++k) {
    const Eigen::VectorXd& x = states[k];
    if (x.size() != dims.n_state)
      throw std::invalid_argument("estimateUncertainty: state " + std::to_string(k) + " has " + std::to_string(x.size()) +
                                  " entries, expected " + std::to_string(dims.n_state));
    if (!x.allFinite()) throw std::invalid_argument("estimateUncertainty: state " + std::to_string(k) + " is not finite");
    nominal.evaluate(*data.nominal, x, nom);
    for (std::size_t t = 0; t < truths.size(); ++t) {
      truths[t]->evaluate(*data.truths[t], x, tru);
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
  est.bounds = scaled(est.raw, s.margin);
  return est;
}

void fitRowBound(const std::vector<double>& error, const std::vector<double>& abs_rate, double max_delta2,
                 double& delta1, double& delta2) {
  if (error.size() != abs_rate.size())
    throw std::invalid_argument("fitRowBound: error has " + std::to_string(error.size()) +
                                " entries, abs_rate " + std::to_string(abs_rate.size()));
  if (error.empty()) throw std::invalid_argument("fitRowBound: no samples");
  if (!(max_delta2 >= 0.0 && max_delta2 < 1.0))
    throw std::invalid_argument("fitRowBound: max_delta2 = " + std::to_string(max_delta2) + ", expected [0, 1)");
  // Only the upper-left Pareto front of the points (rate, error) can be the maximiser of error - D2 rate.
  std::vector<std::pair<double, double>> pts(error.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double e = error[i], r = abs_rate[i];
    if (!(r >= 0.0) || !std::isfinite(e) || !std::isfinite(r))
      throw std::invalid_argument("fitRowBound: sample " + std::to_string(i) + ": rate negative or not finite");
    pts[i] = {r, e};
  }
  std::sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) {
    return a.first < b.first || (a.first == b.first && a.second > b.second);
  });
  std::vector<std::pair<double, double>> front;
  double best_e = -std::numeric_limits<double>::infinity();
  for (const auto& p : pts)
    if (p.second > best_e) {
      front.push_back(p);
      best_e = p.second;
    }
  auto d1Of = [&](double d2) {
    double d1 = 0.0;
    for (const auto& p : front) d1 = std::max(d1, p.second - d2 * p.first);
    return d1;
  };
  auto tightening = [&](double d2) { return d1Of(d2) / (1.0 - d2); };
  // Coarse grid, then a fine grid around the best point (the objective is piecewise smooth in D2).
  const int n = 400;
  double best = 0.0, best_val = tightening(0.0);
  for (int i = 1; i <= n; ++i) {
    const double d2 = max_delta2 * i / n;
    const double v = tightening(d2);
    if (v < best_val) best_val = v, best = d2;
  }
  const double lo = std::max(0.0, best - max_delta2 / n), hi = std::min(max_delta2, best + max_delta2 / n);
  for (int i = 0; i <= n; ++i) {  // ties go to the smaller D2 (a larger one only tightens the row elsewhere)
    const double d2 = lo + (hi - lo) * i / n;
    const double v = tightening(d2);
    if (v < best_val || (v == best_val && d2 < best)) best_val = v, best = d2;
  }
  delta2 = best;
  delta1 = d1Of(best);
}

SampleEstimator::SampleEstimator(const Dimensions& dims)
    : dims_(dims), err_(static_cast<std::size_t>(dims.n_barriers + dims.n_constraints)), rate_(err_.size()) {
  validate(dims);
}

void SampleEstimator::add(const AffineSystem& nominal, const std::vector<const AffineSystem*>& truths,
                          const std::vector<InputSample>& samples) {
  const char* who = "SampleEstimator::add";
  const Dimensions dims = checkFamily(who, nominal, truths);
  if (dims.n_state != dims_.n_state || dims.n_inputs != dims_.n_inputs || dims.n_barriers != dims_.n_barriers ||
      dims.n_constraints != dims_.n_constraints || dims.n_outputs != dims_.n_outputs)
    throw std::invalid_argument(std::string(who) + ": the models' dimensions differ from the estimator's");
  const int nb = dims.n_barriers, k = dims.n_constraints, m = dims.n_outputs;
  AffineTerms nom(dims), tru(dims), at_true(dims);
  const FamilyData data(nominal, truths);
  IoLinearization io(m);
  Eigen::VectorXd delta1(m);
  Eigen::MatrixXd delta2(m, m);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const InputSample& smp = samples[i];
    if (smp.x.size() != dims.n_state || !smp.x.allFinite())
      throw std::invalid_argument(std::string(who) + ": sample " + std::to_string(i) + ": x must be finite with " +
                                  std::to_string(dims.n_state) + " entries");
    if (smp.u.size() != dims.n_inputs || !smp.u.allFinite())
      throw std::invalid_argument(std::string(who) + ": sample " + std::to_string(i) + ": u must be finite with " +
                                  std::to_string(dims.n_inputs) + " entries");
    if ((smp.x_true.size() > 0 && (smp.x_true.size() != dims.n_state || !smp.x_true.allFinite())) ||
        (smp.u_true.size() > 0 && (smp.u_true.size() != dims.n_inputs || !smp.u_true.allFinite())))
      throw std::invalid_argument(std::string(who) + ": sample " + std::to_string(i) +
                                  ": x_true, u_true must be empty or finite of the sizes of x, u");
    nominal.evaluate(*data.nominal, smp.x, nom);
    nom.validate(dims);
    io.compute(nom.LgLfy, nom.Lf2y);
    for (std::size_t t = 0; t < truths.size(); ++t) {
      truths[t]->evaluate(*data.truths[t], smp.x, tru);
      tru.validate(dims);
      checkSameState(nom, tru, dims);
      outputUncertainty(tru, io, m, delta1, delta2);  // eq. (24), state only
      const double hn = delta1.norm(), gn = Eigen::JacobiSVD<Eigen::MatrixXd>(delta2).singularValues()(0);
      delta_H_ = std::max(delta_H_, hn);
      delta_G_ = std::max(delta_G_, gn);
      h_norm_.push_back(hn);
      g_norm_.push_back(gn);
      for (int j = 0; j < nb; ++j) {  // h' = Lfh + Lgh u
        const double nu = nom.Lfh(j) + nom.Lgh.row(j).dot(smp.u);
        const double nu_t = tru.Lfh(j) + tru.Lgh.row(j).dot(smp.u);
        // Signed so that > 0 makes the row worse: B' = scale h' with scale = dB/dh < 0 (barrier.hpp).
        err_[static_cast<std::size_t>(j)].push_back(nu - nu_t);
        rate_[static_cast<std::size_t>(j)].push_back(std::abs(nu));
      }
      // The constraint rows' truth at the plant's state with the torque that reached it (InputSample).
      if (smp.x_true.size() > 0) truths[t]->evaluate(*data.truths[t], smp.x_true, at_true);
      const AffineTerms& tc = smp.x_true.size() > 0 ? at_true : tru;
      const Eigen::VectorXd& u_t = smp.u_true.size() > 0 ? smp.u_true : smp.u;
      for (int c = 0; c < k; ++c) {  // row value A u - b
        const double nu = nom.Acu.row(c).dot(smp.u) - nom.bcu(c);
        const double nu_t = tc.Acu.row(c).dot(u_t) - tc.bcu(c);
        err_[static_cast<std::size_t>(nb + c)].push_back(nu_t - nu);  // > 0 makes A u - b <= 0 worse
        rate_[static_cast<std::size_t>(nb + c)].push_back(std::abs(nu));
      }
    }
  }
  n_samples_ += static_cast<int>(samples.size());
  n_models_ = std::max(n_models_, static_cast<int>(truths.size()));
}

UncertaintyEstimate SampleEstimator::estimate(const SampleEstimatorSettings& s) const {
  if (n_samples_ == 0) throw std::invalid_argument("SampleEstimator: no samples given");
  if (!(s.margin >= 1.0) || !std::isfinite(s.margin))
    throw std::invalid_argument("SampleEstimatorSettings.margin = " + std::to_string(s.margin) + ", expected >= 1");
  if (!(s.max_delta2 >= 0.0 && s.max_delta2 < 1.0))
    throw std::invalid_argument("SampleEstimatorSettings.max_delta2 = " + std::to_string(s.max_delta2) +
                                ", expected [0, 1)");
  const int nb = dims_.n_barriers, k = dims_.n_constraints;
  UncertaintyEstimate est;
  est.raw = UncertaintyBounds::zero(dims_);
  est.raw.delta_H_max = delta_H_;
  est.raw.delta_G_max = delta_G_;
  for (int r = 0; r < nb + k; ++r) {
    double d1 = 0.0, d2 = 0.0;
    std::vector<double> e = err_[static_cast<std::size_t>(r)];
    if (!s.one_sided)
      for (double& v : e) v = std::abs(v);
    fitRowBound(e, rate_[static_cast<std::size_t>(r)], s.max_delta2, d1, d2);
    (r < nb ? est.raw.barrier_delta1(r) : est.raw.constraint_delta1(r - nb)) = d1;
    (r < nb ? est.raw.barrier_delta2(r) : est.raw.constraint_delta2(r - nb)) = d2;
  }
  est.n_states = n_samples_;
  est.n_models = n_models_;
  est.bounds = scaled(est.raw, s.margin);
  est.bounds.barrier_delta2 = est.bounds.barrier_delta2.cwiseMin(s.max_delta2);
  est.bounds.constraint_delta2 = est.bounds.constraint_delta2.cwiseMin(s.max_delta2);
  return est;
}

RowCoverage rowCoverage(const std::string& row, const std::vector<double>& error, const std::vector<double>& abs_rate,
                        double delta1, double delta2) {
  if (error.size() != abs_rate.size())
    throw std::invalid_argument("rowCoverage(" + row + "): error and rate sizes differ");
  RowCoverage c;
  c.row = row;
  c.pairs = static_cast<long>(error.size());
  for (std::size_t i = 0; i < error.size(); ++i)
    if (error[i] > delta1 + delta2 * abs_rate[i]) ++c.exceeded;
  return c;
}

std::vector<RowCoverage> SampleEstimator::coverage(const UncertaintyBounds& b, bool two_sided) const {
  b.validate(dims_);
  std::vector<RowCoverage> out;
  const std::vector<double> zero(h_norm_.size(), 0.0);
  out.push_back(rowCoverage("delta_H", h_norm_, zero, b.delta_H_max, 0.0));
  out.push_back(rowCoverage("delta_G", g_norm_, zero, b.delta_G_max, 0.0));
  const int nb = dims_.n_barriers, k = dims_.n_constraints;
  for (int r = 0; r < nb + k; ++r) {
    std::vector<double> e = err_[static_cast<std::size_t>(r)];
    if (two_sided)
      for (double& v : e) v = std::abs(v);
    const bool bar = r < nb;
    const int j = bar ? r : r - nb;
    out.push_back(rowCoverage((bar ? "barrier_" : "constraint_") + std::to_string(j), e,
                              rate_[static_cast<std::size_t>(r)],
                              bar ? b.barrier_delta1(j) : b.constraint_delta1(j),
                              bar ? b.barrier_delta2(j) : b.constraint_delta2(j)));
  }
  return out;
}

UncertaintyEstimate estimateUncertaintyFromSamples(const AffineSystem& nominal,
                                                   const std::vector<const AffineSystem*>& truths,
                                                   const std::vector<InputSample>& samples,
                                                   const SampleEstimatorSettings& settings) {
  SampleEstimator est(nominal.dimensions());
  est.add(nominal, truths, samples);
  return est.estimate(settings);
}

}  // namespace rcbf::control
