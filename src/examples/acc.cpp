// Example "acc": adaptive cruise control after Ames, Grizzle, Tabuada (CDC 2014), the paper's ref. [11].
#include "setup.hpp"

#include <cmath>

namespace rcbf::control::detail {
namespace {

constexpr double kMass = 1650.0;                     // kg, nominal
constexpr double kF0 = 0.1, kF1 = 5.0, kF2 = 0.25;   // rolling / aerodynamic drag F_r = f0 + f1 v + f2 v^2 [N]
constexpr double kGrav = 9.81;
constexpr double kVd = 24.0;                         // m/s, desired speed
constexpr double kVlead = 14.0;                      // m/s, lead car speed (constant)
constexpr double kTh = 1.8;                          // s, time headway: h = z - T_h v >= 0
constexpr double kGamma = 0.5;                       // barrier gain (exponential: 1/s)
constexpr double kUmax = 0.3 * kMass * kGrav;        // N, |u| <= 0.3 m g (model-free, Remark 2)

double drag(double factor, double v) { return factor * (kF0 + kF1 * v + kF2 * v * v); }

// x = [xi, v, z]: xi = integral of (v - v_d) (output, relative degree two), v speed, z distance to the lead car.
class AccModel final : public AffineSystem {
 public:
  AccModel(double m, double drag_factor) : m_(m), c_(drag_factor) {}
  Dimensions dimensions() const override { return {3, 1, 1, 1, 0}; }
  void evaluate(SystemData&, const Eigen::VectorXd& x, AffineTerms& out) const override {
    const double v = x(1), z = x(2), fr = drag(c_, v);
    out.y(0) = x(0);              // y = xi
    out.dy(0) = v - kVd;          // y' = v - v_d
    out.Lf2y(0) = -fr / m_;       // y'' = v' = (u - F_r)/m
    out.LgLfy(0, 0) = 1.0 / m_;
    out.h(0) = z - kTh * v;       // headway barrier, relative degree one
    out.Lfh(0) = kVlead - v + kTh * fr / m_;
    out.Lgh(0, 0) = -kTh / m_;
  }

 private:
  double m_, c_;
};

class AccFlow final : public hybrid::HybridSystem {
 public:
  AccFlow(double m, double drag_factor) : m_(m), c_(drag_factor) {}
  int stateSize() const override { return 3; }
  int inputSize() const override { return 1; }
  void flow(double, const hybrid::ConstVecRef& x, const hybrid::ConstVecRef& u, hybrid::VecRef xdot) override {
    xdot(0) = x(1) - kVd;
    xdot(1) = (u(0) - drag(c_, x(1))) / m_;
    xdot(2) = kVlead - x(1);
  }

 private:
  double m_, c_;
};

}  // namespace

ExampleSetup makeAcc(ExampleConfig& c) {
  if (c.t_final == 0.0) c.t_final = 40.0;
  if (c.dt == 0.0) c.dt = 1e-2;
  ExampleSetup s;
  s.nominal = std::make_unique<AccModel>(kMass, 1.0);
  for (double mf : {c.mass_factor_min, 1.0, c.mass_factor_max})
    for (double df : {c.drag_factor_min, 1.0, c.drag_factor_max})
      s.family.push_back(std::make_unique<AccModel>(mf * kMass, df));
  for (double v = 5.0; v <= 30.0 + 1e-9; v += 2.5) s.states.push_back((Eigen::VectorXd(3) << 0.0, v, 50.0).finished());
  s.truth = std::make_unique<AccFlow>(c.mass_factor * kMass, c.drag_factor);
  s.settings.eps = 0.5;
  s.settings.p = 10.0;
  s.settings.p1 = s.settings.p2 = 5.0;
  s.settings.barriers = {BarrierSettings{c.barrier, kGamma, 1e-9}};
  s.settings.u_min = Eigen::VectorXd::Constant(1, -kUmax);
  s.settings.u_max = Eigen::VectorXd::Constant(1, kUmax);
  s.x0 = (Eigen::VectorXd(3) << 0.0, 20.0, 100.0).finished();
  s.t_final = c.t_final;
  s.dt = c.dt;
  s.input_limit = kUmax;
  s.state_names = {"xi", "v", "z"};
  s.input_names = {"u"};
  s.safety = [](const Eigen::VectorXd& x) { return x(2) - kTh * x(1); };
  s.cbf_h = s.safety;
  s.tracking_error = [](const Eigen::VectorXd& x) { return std::abs(x(1) - kVd); };
  return s;
}

}  // namespace rcbf::control::detail
