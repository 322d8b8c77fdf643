#pragma once
// A feedback law u = k(t, x), applied by the simulator as a zero-order hold: sampled at t_k, held over
// [t_k, t_k + T) (T = SimulationSettings::control_period).
#include <Eigen/Dense>
#include <functional>
#include <utility>

namespace rcbf::hybrid {

class Controller {
 public:
  virtual ~Controller() = default;
  // The input to hold from sample time t, given the sampled state x. Size: HybridSystem::inputSize().
  virtual Eigen::VectorXd compute(double t, const Eigen::VectorXd& x) = 0;
};

// A Controller from a callable, e.g. FunctionController([](double t, const Eigen::VectorXd& x) { ... }).
class FunctionController final : public Controller {
 public:
  using Law = std::function<Eigen::VectorXd(double, const Eigen::VectorXd&)>;
  explicit FunctionController(Law law) : law_(std::move(law)) {}
  Eigen::VectorXd compute(double t, const Eigen::VectorXd& x) override { return law_(t, x); }

 private:
  Law law_;
};

// u = 0 of size m, for passive runs.
class ZeroController final : public Controller {
 public:
  explicit ZeroController(int m) : u_(Eigen::VectorXd::Zero(m)) {}
  Eigen::VectorXd compute(double, const Eigen::VectorXd&) override { return u_; }

 private:
  Eigen::VectorXd u_;
};

}  // namespace rcbf::hybrid
