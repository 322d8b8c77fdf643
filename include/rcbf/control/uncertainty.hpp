#pragma once
// Bounded model uncertainty (eqs. 24, 39, 49-51) and an estimator of the bounds from a family of true models.
//
// With the nominal precontrol u = u* + L^-1 mu (eqs. 21-22, L = nominal L_g L_f y):
//  - outputs, eq. (24):   y'' = mu + D1 + D2 mu,  D1 = Lf2y_t - L_t L^-1 Lf2y,  D2 = L_t L^-1 - I;
//  - barrier j (VIOL, eq. 43):  nominal  h' = a mu + b  with a = Lgh L^-1, b = Lfh + Lgh u*; true  h'_t = a_t mu + b_t.
//    We split a_t = (1 + d2) a + r with d2 = (a_t . a)/|a|^2 - 1 (projection) and r orthogonal to a, so that
//      h'_t = mu_h + d1 + d2 mu_h,   mu_h = a mu + b,   d1 = b_t - (1 + d2) b + r mu      (eq. 49 in units of h')
//    and r mu = (Lgh_t - (1 + d2) Lgh)(u - u*) is bounded over the model-free input box u_min <= u <= u_max
//    (which the controller keeps hard). Hence  |d1| <= |b_t - (1 + d2) b| + max_box |(Lgh_t - (1+d2) Lgh)(u - u*)|.
//    The controller maps these h'-bounds to the barrier B of its kind: B' = scale h' (barrier.hpp), so
//    Delta_1^b = |scale| d1 and Delta_2^b = d2 (eq. 51) at the current state.
//  - constraint row i: the same construction on  c = Acu u - bcu  (row value, <= 0 is satisfied).
#include "rcbf/control/system.hpp"

#include <string>
#include <vector>

namespace rcbf::control {

// Bounds used by the robust QP (59). All entries >= 0 and finite. Units: delta_H_max like y'' ; delta_G_max,
// *_delta2 dimensionless; barrier_delta1 like h' (unit of h per second); constraint_delta1 like the row A u - b.
struct UncertaintyBounds {
  double delta_H_max = 0.0;          // |Delta_1|_2 <= delta_H_max, eq. (39)
  double delta_G_max = 0.0;          // |Delta_2|_2 (induced 2-norm) <= delta_G_max, eq. (39)
  Eigen::VectorXd barrier_delta1;    // n_b, Delta_{1,max}^b of eq. (51), on h'
  Eigen::VectorXd barrier_delta2;    // n_b, Delta_{2,max}^b of eq. (51)
  Eigen::VectorXd constraint_delta1; // k, Delta_{1,max}^c
  Eigen::VectorXd constraint_delta2; // k, Delta_{2,max}^c
  double margin = 1.0;               // factor that was applied to the raw estimates (recorded, informational)

  // All-zero bounds of the right sizes (the robust QP then equals the nominal one).
  static UncertaintyBounds zero(const Dimensions& dims);
  // Throws std::invalid_argument naming the field on a size mismatch or a negative / non-finite entry.
  void validate(const Dimensions& dims) const;
};

// Every bound multiplied by `margin` (and margin recorded), e.g. raw estimates times a safety factor.
UncertaintyBounds scaled(UncertaintyBounds bounds, double margin);

// The uncertainty at one state between a nominal and a true model (both evaluated at the same x; y, dy, h must
// agree since they are functions of the state). u_min/u_max: the model-free input box (may be empty = unbounded,
// then the r mu part of d1 is +inf unless r == 0).
struct PointUncertainty {
  Eigen::VectorXd delta1;             // m, eq. (24)
  Eigen::MatrixXd delta2;             // m x m, eq. (24)
  Eigen::VectorXd barrier_delta1;     // n_b, |d1| bound as above (units of h')
  Eigen::VectorXd barrier_delta2;     // n_b, |d2|
  Eigen::VectorXd constraint_delta1;  // k
  Eigen::VectorXd constraint_delta2;  // k
};
PointUncertainty pointUncertainty(const AffineTerms& nominal, const AffineTerms& truth, const Dimensions& dims,
                                  const Eigen::VectorXd& u_min = {}, const Eigen::VectorXd& u_max = {});

struct EstimatorSettings {
  double margin = 1.2;    // >= 1: every raw maximum is multiplied by this factor
  Eigen::VectorXd u_min;  // model-free input box used to bound r mu (see above); empty = none
  Eigen::VectorXd u_max;
};

struct UncertaintyEstimate {
  UncertaintyBounds bounds;  // raw maxima times margin
  UncertaintyBounds raw;     // raw maxima (margin = 1)
  int n_states = 0;
  int n_models = 0;
};

// Evaluates pointUncertainty for every (true model, state) pair and keeps the largest norms. Throws
// std::invalid_argument on empty inputs, dimension mismatch between the models, wrong state length, a
// non-finite state, or margin < 1.
UncertaintyEstimate estimateUncertainty(const AffineSystem& nominal, const std::vector<const AffineSystem*>& truths,
                                        const std::vector<Eigen::VectorXd>& states,
                                        const EstimatorSettings& settings = {});

// ---------------------------------------------------------------------------------------------------------------
// Row bounds fitted to closed-loop samples (the method the walking experiment uses).
//
// The projection split above bounds the off-axis part r mu over the whole input box; for a row as sensitive to u
// as a ground reaction force that bound exceeds the row's own range (hundreds of newtons for RABBIT) and the
// robust QP has no solution. Eq. (49) only needs, for the rate nu = a mu + b of a row (nominal h' or A u - b) and
// its true value nu_t at the same (x, u), that  nu_t - nu = D1 + D2 nu  with |D1| <= Delta_1, |D2| <= Delta_2.
// Such D1, D2 exist at a sample exactly when  |nu_t - nu| <= Delta_1 + Delta_2 |nu|  (two-sided, the paper's
// norm bound 51). The robust rows (57-58) use only the side that makes the row worse: for a row nu <= rhs the
// worst case is nu_t = nu + Delta_1 + Delta_2 |nu|, so one-sided bounds  nu_t - nu <= Delta_1 + Delta_2 |nu|
// (constraint rows A u - b <= 0: nu_t > nu; barrier rows B' = scale h' <= kappa with scale < 0: h'_t < h')
// give the same rows and the same guarantee with less conservatism (a load that always adds to the normal force
// never has to be assumed to remove it). fitRowBound() returns the pair that holds at every sample and minimises
// the tightening of the robust row at its boundary, Delta_1 / (1 - Delta_2), over Delta_2 in [0, max_delta2],
// with Delta_1 >= 0. A load that scales a contact force (N_t ~ (1 + load/m) N) becomes a Delta_2, not a Delta_1 of
// the size of the force. The bound holds on the sampled (x, u) distribution, which is why the samples come from
// closed-loop runs of the controllers that use it (walking/bounds/bounds_estimate.hpp iterates: walks, fit, walks
// with the fitted bounds, re-fit).

// A state and the input applied there. With measurement and actuation errors (a controller that reads an estimate x
// and commands u while the plant is at x_true and receives u_true): the constraint rows' error is the true row at
// (x_true, u_true) against the nominal row at (x, u), i.e. the fitted Delta_1^c, Delta_2^c cover the estimation
// and actuation errors as they cover the model's (eq. 51; the margin of a measurement-robust row, Dean et al.
// 2020, fitted instead of bounded by Lipschitz constants). Empty x_true / u_true: x / u (no such errors). The CLF
// and barrier rows stay evaluated at one state x (eq. 24: y, dy, h are functions of the state).
struct InputSample {
  Eigen::VectorXd x;
  Eigen::VectorXd u;
  Eigen::VectorXd x_true;
  Eigen::VectorXd u_true;
};

// The smallest-tightening (Delta_1 >= 0, Delta_2 in [0, max_delta2]) with error[i] <= Delta_1 + Delta_2
// abs_rate[i] for all i (see above; pass |error| for the two-sided bound). Throws std::invalid_argument on size
// mismatch, empty input, non-finite entries, a negative rate, or max_delta2 outside [0, 1).
void fitRowBound(const std::vector<double>& error, const std::vector<double>& abs_rate, double max_delta2,
                 double& delta1, double& delta2);

struct SampleEstimatorSettings {
  double margin = 1.2;       // >= 1: multiplies every fitted bound (Delta_2 capped at max_delta2 afterwards)
  double max_delta2 = 0.9;   // in [0, 1): the robust rows keep the sign of nu (1 - Delta_2 > 0)
  bool one_sided = true;     // bound the error on the side that makes each row worse (false: |error|, eq. 51)
};

// The coverage of bounds on a set of samples: for each row, how many of the (true model, sample) pairs have an
// uncertainty beyond the row's bound. Rows, in order: delta_H (|Delta_1| > delta_H_max, eq. 39), delta_G
// (|Delta_2| > delta_G_max), barrier j (error > Delta_1^b + Delta_2^b |nu|, eq. 51), constraint c (the same).
struct RowCoverage {
  std::string row;     // "delta_H", "delta_G", "barrier_<j>", "constraint_<c>"
  long pairs = 0;      // (true model, sample) pairs
  long exceeded = 0;   // pairs whose uncertainty exceeds the bound (strictly)
  double fraction() const { return pairs ? static_cast<double>(exceeded) / static_cast<double>(pairs) : 0.0; }
};

// The same count on given per-pair values: exceeded = #{i : error[i] > delta1 + delta2 * abs_rate[i]}.
RowCoverage rowCoverage(const std::string& row, const std::vector<double>& error, const std::vector<double>& abs_rate,
                        double delta1, double delta2);

// Collects (error, rate) pairs of every row over (true model, sample) pairs from any number of families (e.g. one
// per walking step: its gait and barrier window), then fits the bounds: delta_H_max, delta_G_max as in
// estimateUncertainty (state-only, eq. 24), barrier and constraint bounds by fitRowBound. coverage() counts, on
// the collected pairs, those that exceed given bounds (a held-out check: collect samples the fit never saw).
class SampleEstimator {
 public:
  explicit SampleEstimator(const Dimensions& dims);
  // Throws std::invalid_argument like estimateUncertainty (empty family, dimension mismatch) and on a sample
  // whose x or u is non-finite or of the wrong length.
  void add(const AffineSystem& nominal, const std::vector<const AffineSystem*>& truths,
           const std::vector<InputSample>& samples);
  int samples() const { return n_samples_; }
  // Throws std::invalid_argument without samples or on bad settings.
  UncertaintyEstimate estimate(const SampleEstimatorSettings& settings = {}) const;
  // Per row (RowCoverage order) the pairs collected so far whose uncertainty exceeds `bounds` (one-sided errors
  // as collected; two_sided: |error|). Throws std::invalid_argument if `bounds` does not fit the dimensions.
  std::vector<RowCoverage> coverage(const UncertaintyBounds& bounds, bool two_sided = false) const;

 private:
  Dimensions dims_;
  int n_samples_ = 0;
  int n_models_ = 0;
  double delta_H_ = 0.0, delta_G_ = 0.0;
  std::vector<double> h_norm_, g_norm_;          // per pair: |Delta_1|, |Delta_2| (eq. 24)
  std::vector<std::vector<double>> err_, rate_;  // per row: barriers, then constraints
};

// One family: SampleEstimator(dims).add(...), estimate(settings).
UncertaintyEstimate estimateUncertaintyFromSamples(const AffineSystem& nominal,
                                                   const std::vector<const AffineSystem*>& truths,
                                                   const std::vector<InputSample>& samples,
                                                   const SampleEstimatorSettings& settings = {});

}  // namespace rcbf::control
