#pragma once
// The uncertainty bounds file of the robust controllers (paper eqs. 39, 51): the row bounds for the model with the
// footstep barriers and the contact rows, and how they were fitted (walking/bounds/bounds_estimate.hpp writes it;
// config/bounds_15kg.yaml is the shipped one).
#include "rcbf/control/uncertainty.hpp"
#include "rcbf/walking/config/experiment_config.hpp"

#include <string>
#include <vector>

namespace rcbf::walking {

// A bounds file: the bounds for the model with the footstep barriers (rows h1, h2, h3) and the three contact rows,
// and how they were made.
struct BoundsFile {
  control::UncertaintyBounds bounds;  // n_b = 3 (h1, h2, h3), k = 3 (contact rows); margin applied
  control::UncertaintyBounds raw;     // before the margin
  double margin = 1.0;
  double load_max = 0.0;              // kg
  std::vector<double> loads;          // kg, the true-model family
  std::string load_position;          // "torso_com", metres from the hip, or "U[a, b]" (a declared range)
  LinkErrorSet link_errors;           // the declared per-link errors of the fitted set
  int n_truths = 0;                   // true models of the fit (mirrors of asymmetric ones included)
  int n_states = 0;
  // The coverage check on held-out draws of the declared set (draws the fit never saw): per row, the fraction
  // of (sample, truth) pairs whose uncertainty exceeds its bound (bounds_coverage.hpp). Empty: not checked.
  int coverage_draws = 0;
  long coverage_samples = 0;
  std::vector<control::RowCoverage> coverage;
  std::string method;                 // in words
  std::string version;                // rcbf version that wrote it
  std::string qp_kernel;              // the QP kernel of the walks it was fitted to (qp::Kernel)
};

// The bounds for a controller of dimensions `dims`: all of them for n_b = 3, k = 3; the barrier entries dropped
// for n_b = 0 (clf, robust-clf). Throws rcbf::InputError for other sizes.
control::UncertaintyBounds boundsFor(const BoundsFile& file, const control::Dimensions& dims);

// YAML I/O; loadBoundsFile throws rcbf::InputError "FILE: KEY: expected ..." on a bad file.
BoundsFile loadBoundsFile(const std::string& path);
std::string boundsToYaml(const BoundsFile& file);
void saveBoundsFile(const BoundsFile& file, const std::string& path);

}  // namespace rcbf::walking
