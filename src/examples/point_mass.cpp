// Example "point-mass": m p'' = u + F in the plane, target behind the wall p_x <= x_wall.
#include "setup.hpp"

#include <cmath>

namespace rcbf::control::detail {
namespace {

constexpr double kMass = 1.0;     // kg, nominal
constexpr double kWall = 1.0;     // m, safe set p_x <= kWall
constexpr double kGammaB = 2.0;   // 1/s, eq. (20)
constexpr double kGamma = 4.0;    // barrier gain (exponential: 1/s)
constexpr double kUmax = 5.0;     // N, |u_i| <= kUmax (model-free, Remark 2)
constexpr double kVmax = 2.0;     // m/s, speed box the bounds are estimated over

// x = [p_x, p_y, v_x, v_y]; the model with mass m and a constant force F (nominal: F = 0).
class PointMassModel final : public AffineSystem {
 public:
  PointMassModel(double m, double fx, double fy, double tx, double ty) : m_(m), fx_(fx), fy_(fy), tx_(tx), ty_(ty) {}
  Dimensions dimensions() const override { return {4, 2, 2, 1, 0}; }
  void evaluate(SystemData&, const Eigen::VectorXd& x, AffineTerms& out) const override {
    out.y << x(0) - tx_, x(1) - ty_;  // y = p - target
    out.dy << x(2), x(3);
    out.Lf2y << fx_ / m_, fy_ / m_;   // y'' = (u + F)/m
    out.LgLfy.setIdentity();
    out.LgLfy /= m_;
    // g = x_wall - p_x: g' = -v_x, g'' = -(u_x + F_x)/m  ->  eq. (20).
    const Eigen::RowVector2d LgLfg(-1.0 / m_, 0.0);
    setPositionBarrier(kGammaB, kWall - x(0), -x(2), -fx_ / m_, LgLfg, 0, out.h, out.Lfh, out.Lgh);
  }

 private:
  double m_, fx_, fy_, tx_, ty_;
};

class PointMassFlow final : public hybrid::HybridSystem {
 public:
  PointMassFlow(double m, double fx, double fy) : m_(m), fx_(fx), fy_(fy) {}
  int stateSize() const override { return 4; }
  int inputSize() const override { return 2; }
  void flow(double, const hybrid::ConstVecRef& x, const hybrid::ConstVecRef& u, hybrid::VecRef xdot) override {
    xdot(0) = x(2);
    xdot(1) = x(3);
    xdot(2) = (u(0) + fx_) / m_;
    xdot(3) = (u(1) + fy_) / m_;
  }

 private:
  double m_, fx_, fy_;
};

}  // namespace

ExampleSetup makePointMass(ExampleConfig& c) {
  if (c.t_final == 0.0) c.t_final = 8.0;
  if (c.dt == 0.0) c.dt = 1e-3;
  ExampleSetup s;
  s.nominal = std::make_unique<PointMassModel>(kMass, 0.0, 0.0, c.target_x, c.target_y);
  for (double mf : {c.mass_factor_min, 1.0, c.mass_factor_max})
    for (double fx : {-c.force_max, 0.0, c.force_max})
      for (double fy : {-c.force_max, 0.0, c.force_max})
        s.family.push_back(std::make_unique<PointMassModel>(mf * kMass, fx, fy, c.target_x, c.target_y));
  // The uncertainty depends on the state only through v_x (linearly): the corners of the speed box suffice;
  // positions are sampled for completeness.
  for (double px : {-0.5, 0.5, 1.2})
    for (double vx : {-kVmax, 0.0, kVmax})
      for (double vy : {-kVmax, kVmax}) s.states.push_back((Eigen::VectorXd(4) << px, 0.0, vx, vy).finished());
  s.truth = std::make_unique<PointMassFlow>(c.mass_factor * kMass, c.force_x, c.force_y);
  s.settings.eps = 0.5;
  s.settings.p = 10.0;
  s.settings.p1 = s.settings.p2 = 5.0;
  s.settings.barriers = {BarrierSettings{c.barrier, kGamma, 1e-9}};
  s.settings.u_min = Eigen::Vector2d::Constant(-kUmax);
  s.settings.u_max = Eigen::Vector2d::Constant(kUmax);
  s.x0 = Eigen::VectorXd::Zero(4);
  s.t_final = c.t_final;
  s.dt = c.dt;
  s.input_limit = kUmax;
  s.state_names = {"px", "py", "vx", "vy"};
  s.input_names = {"ux", "uy"};
  s.safety = [](const Eigen::VectorXd& x) { return kWall - x(0); };
  s.cbf_h = [](const Eigen::VectorXd& x) { return kGammaB * (kWall - x(0)) - x(2); };
  const double tx = c.target_x, ty = c.target_y;
  s.tracking_error = [tx, ty](const Eigen::VectorXd& x) { return std::hypot(x(0) - tx, x(1) - ty); };
  return s;
}

}  // namespace rcbf::control::detail
