#pragma once
// Signal models of a sampled-data loop between a plant and its controller (docs/sensing.md): what a sensor makes of
// a signal and what an actuator makes of a command, per sample of the zero-order hold (simulator.hpp). Fixed-size
// (N channels), allocation-free, deterministic: the walking experiment's sensing model (walking/walk/sensing.hpp)
// is built from them.
//   quantise            an encoder: the nearest multiple of the count width
//   DifferenceFilter    the velocity estimate of a sampled position: a backward difference, low-pass filtered
//   DelayLine           the command of sample k applied from sample k + d
//   FirstOrderLag       an actuator's first-order lag T_a y' = u - y under a held command
#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <stdexcept>

namespace rcbf::hybrid {

// The nearest multiple of `step` (an encoder reading of `counts` per revolution: step = 2 pi / counts); step 0: x.
// |quantise(x, step) - x| <= step / 2.
inline double quantise(double x, double step) { return step > 0.0 ? step * std::nearbyint(x / step) : x; }

// The filtered backward difference of a sampled signal y_k (period T, filter time constant T_f >= 0):
//   w_k = (y_k - y_(k-1)) / T,   v_k = v_(k-1) + a (w_k - v_(k-1)),   a = 1 - exp(-T / T_f)  (a = 1 for T_f = 0),
// the exact sampling of the first-order low-pass 1 / (T_f s + 1) driven by the difference. Its transfer function
// from y to v is  H(z) = a (1 - z^-1) / (T (1 - (1 - a) z^-1)).  reset(y, v) starts it (the first update after a
// reset differences against y). dt: the time since the previous update (T except where the sample clock restarts).
template <int N>
class DifferenceFilter {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  DifferenceFilter() = default;
  explicit DifferenceFilter(double T_f) : T_f_(T_f) {
    if (!(T_f >= 0.0)) throw std::invalid_argument("DifferenceFilter: T_f >= 0 expected");
  }
  void reset(const Vec& y, const Vec& v) {
    y_ = y;
    v_ = v;
  }
  // The estimate after the sample y taken dt after the previous one (dt > 0).
  const Vec& update(const Vec& y, double dt) {
    const double a = T_f_ > 0.0 ? -std::expm1(-dt / T_f_) : 1.0;
    v_ += a * ((y - y_) / dt - v_);
    y_ = y;
    return v_;
  }
  const Vec& velocity() const { return v_; }
  const Vec& position() const { return y_; }

 private:
  double T_f_ = 0.0;
  Vec y_ = Vec::Zero(), v_ = Vec::Zero();
};

// The steady-state error amplitude of DifferenceFilter (period T, time constant T_f) on y = A sin(w t) with A = 1:
// |H(e^(j w T)) - j w|, the closed form the velocity estimate's error on a sinusoid is checked against.
double differenceFilterErrorGain(double w, double T, double T_f);

// The gains of a sampled position-velocity observer (an alpha-beta filter): with the prediction over one period T
//   q- = q + T v + T^2/2 a,  v- = v + T a   (a: a model's acceleration)
// and the correction by the innovation r = y - q-:  q = q- + alpha r,  v = v- + (beta / T) r,
// the estimation error of a constant-acceleration signal obeys e_(k+1) = [[1-alpha, (1-alpha) T], [-beta/T, 1-beta]]
// e_k, whose characteristic polynomial z^2 - (2 - alpha - beta) z + (1 - alpha) has the double root p = exp(-w T)
// for  alpha = 1 - p^2,  beta = (1 - p)^2:  the sampling of a critically damped error with bandwidth w (rad/s).
struct AlphaBeta {
  double alpha = 1.0, beta = 1.0;
};
inline AlphaBeta alphaBetaGains(double w, double T) {
  const double p = std::exp(-w * T);
  return {1.0 - p * p, (1.0 - p) * (1.0 - p)};
}

// A delay of d samples (0 <= d <= kMaxDelay): push(u_k) returns u_(k-d). fill(u) sets every held command (the
// commands before the first push).
template <int N>
class DelayLine {
 public:
  static constexpr int kMaxDelay = 10;
  using Vec = Eigen::Matrix<double, N, 1>;
  explicit DelayLine(int d = 0) : d_(d) {
    if (d < 0 || d > kMaxDelay) throw std::invalid_argument("DelayLine: d must be in [0, 10]");
    fill(Vec::Zero());
  }
  void fill(const Vec& u) { buf_.fill(u); }
  const Vec& push(const Vec& u) {
    head_ = (head_ + 1) % kSize;
    buf_[static_cast<std::size_t>(head_)] = u;
    return buf_[static_cast<std::size_t>((head_ + kSize - d_) % kSize)];
  }
  // Applies f to every held command (e.g. a relabelling of the channels).
  template <class F>
  void apply(F&& f) {
    for (Vec& u : buf_) u = f(u);
  }
  int delay() const { return d_; }
  // The command that the next push returns when d >= 1 (u_(k+1-d) after the push of u_k): already held.
  const Vec& upcoming(int j = 0) const {
    return buf_[static_cast<std::size_t>((head_ + 1 + j + kSize - d_) % kSize)];
  }

 private:
  static constexpr int kSize = kMaxDelay + 1;
  int d_ = 0, head_ = 0;
  std::array<Vec, kSize> buf_;
};

// First-order lag T_a y' = u - y (T_a >= 0; 0: y = u). Under a command u held over an interval of length h from
// y_0 the output is y(t) = u + (y_0 - u) exp(-t / T_a); hold(u, h) returns its mean over the interval,
//   u + (y_0 - u) (T_a / h) (1 - exp(-h / T_a)),
// the held value that gives the same impulse, and advance(u, h) moves y to y(h).
template <int N>
class FirstOrderLag {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  explicit FirstOrderLag(double T_a = 0.0) : T_a_(T_a) {
    if (!(T_a >= 0.0)) throw std::invalid_argument("FirstOrderLag: T_a >= 0 expected");
  }
  void reset(const Vec& y) { y_ = y; }
  Vec hold(const Vec& u, double h) const {
    if (!(T_a_ > 0.0) || !(h > 0.0)) return u;
    return u + (y_ - u) * (-std::expm1(-h / T_a_) * T_a_ / h);
  }
  void advance(const Vec& u, double h) {
    if (!(T_a_ > 0.0)) {
      y_ = u;
      return;
    }
    y_ = u + (y_ - u) * std::exp(-h / T_a_);
  }
  const Vec& output() const { return y_; }
  Vec& output() { return y_; }

 private:
  double T_a_ = 0.0;
  Vec y_ = Vec::Zero();
};

}  // namespace rcbf::hybrid
