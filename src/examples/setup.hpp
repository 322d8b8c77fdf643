#pragma once
// Internal: what each example provides to the common runner (runner.cpp).
#include "rcbf/examples/control.hpp"
#include "rcbf/hybrid/system.hpp"

#include <functional>
#include <memory>

namespace rcbf::control::detail {

struct ExampleSetup {
  std::unique_ptr<AffineSystem> nominal;                // what the controller sees
  std::vector<std::unique_ptr<AffineSystem>> family;    // true models spanning the uncertainty ranges
  std::vector<Eigen::VectorXd> states;                  // states the bounds are estimated over
  std::unique_ptr<hybrid::HybridSystem> truth;          // the simulated true model
  ControllerSettings settings;
  Eigen::VectorXd x0;
  double t_final = 0.0, dt = 0.0, input_limit = 0.0;
  std::vector<std::string> state_names, input_names;
  std::function<double(const Eigen::VectorXd&)> safety, cbf_h, tracking_error;
};

ExampleSetup makePointMass(ExampleConfig& config);  // fills config defaults
ExampleSetup makeAcc(ExampleConfig& config);

}  // namespace rcbf::control::detail
