#pragma once
// Gait libraries (docs/experiment.md): a step-length library (the paper's experiment: gaits for step lengths
// 0.30-0.60 m, each step tracking the blend for the distance to the next stone), and a grid of such libraries
// indexed by the torso load they were designed for (the adaptive controller picks the gaits of its load
// estimate). Blends are linear in the Bezier coefficients, the phase range and the post-impact phase velocity; a
// blend is not exactly hybrid invariant, which the post-impact correction (startGaitAt) absorbs.
#include "rcbf/walking/gait/gait.hpp"

#include <string>
#include <utility>
#include <vector>

namespace rcbf::walking {

// A weighted sum of gaits of one degree (weights >= 0 summing to 1): alpha, theta+, theta- and dtheta+ (from
// the files' properties) blended. Throws std::invalid_argument on an empty list or mixed degrees.
Gait blendGaits(const std::vector<std::pair<double, const GaitFile*>>& parts, double& dtheta_plus);

// The same gait on the phase interval [theta_from, theta-] (theta+ < theta_from < theta-): the Bezier polynomial
// subdivided at s0 = (theta_from - theta+) / (theta- - theta+) by de Casteljau's algorithm, so that the new
// gait's h_d equals the old one on that interval (exactly, up to round-off). With startGaitAt at the current
// state this switches gaits in the middle of a step without a jump in y or y'.
Gait restrictGait(const Gait& gait, double theta_from);

// Gaits for several step lengths of one model, sorted by step length.
class GaitLibrary {
 public:
  GaitLibrary() = default;
  // Throws std::invalid_argument on an empty list.
  explicit GaitLibrary(std::vector<GaitFile> gaits);
  const std::vector<GaitFile>& gaits() const { return gaits_; }
  // Index of the gait whose step length is closest to `distance` (m).
  int closest(double distance) const;
  // The blend of the two library gaits around `distance` (linear in the step length); outside the library's
  // range, or with one gait, the closest gait itself.
  Gait gaitFor(double distance, double& dtheta_plus) const;
  // The weights of gaitFor (indices into gaits()).
  std::vector<std::pair<double, int>> weights(double distance) const;

 private:
  std::vector<GaitFile> gaits_;
};

// Gaits on a grid of step lengths x step heights (stones at different heights, docs/gait.md "Stepping stones at
// different heights"): each gait is periodic on a staircase of its rise (GaitProperties::step_height); a step to a
// stone at distance L and height dh tracks the bilinear blend of the four gaits around (L, dh), clamped to the
// grid (a node's gait itself, exactly, at a node). The blend is linear in alpha, theta+, theta- and dtheta+ as
// GaitLibrary's; startGaitAt absorbs its hybrid-invariance defect.
class StepHeightLibrary {
 public:
  // Throws rcbf::InputError unless the gaits fill a grid lengths x heights (each a distinct value to 1e-9 m,
  // one gait per node) of one degree.
  explicit StepHeightLibrary(std::vector<GaitFile> gaits);
  // Reads the rabbit_*.yaml of `folder` whose step height lies in [min_height, max_height] (to 1e-9 m; a built
  // library keeps its infeasible gaits aside, so a full grid may be a band of its heights); throws
  // rcbf::InputError naming a missing folder, a bad file or a grid with holes.
  static StepHeightLibrary load(const std::string& folder, double min_height = -1.0, double max_height = 1.0);
  const std::vector<double>& lengths() const { return lengths_; }
  const std::vector<double>& heights() const { return heights_; }
  // The gait at node (i, j): lengths()[i], heights()[j].
  const GaitFile& gait(int i, int j) const;
  // The bilinear blend for a step of length `distance` and height `height` (m).
  Gait gaitFor(double distance, double height, double& dtheta_plus) const;

 private:
  std::vector<double> lengths_, heights_;
  std::vector<GaitFile> gaits_;  // gaits_[i * heights_.size() + j]
};

// Step-height libraries (StepHeightLibrary) for several design loads at one load position: masses (kg,
// increasing), each a folder FOLDER/<cellName(mass)>; the adaptive controller's gaits on a terrain with heights.
// gaitFor blends the two libraries around the mass (clamped to the masses) linearly, each one's bilinear blend for
// (distance, height): a node's gait itself at a node mass.
class StepHeightGrid {
 public:
  // Throws rcbf::InputError on an empty or non-increasing mass axis or a library count that does not match it.
  StepHeightGrid(std::vector<double> masses, std::vector<StepHeightLibrary> libraries);
  // Reads each mass's library (StepHeightLibrary::load with [min_height, max_height]); throws rcbf::InputError
  // naming a missing folder, a bad file or a grid with holes.
  static StepHeightGrid load(const std::string& folder, std::vector<double> masses, double min_height,
                             double max_height);
  // "m<mass>" (shortest round-trip number), e.g. m0, m7.5, m15.
  static std::string cellName(double mass);
  const std::vector<double>& masses() const { return masses_; }
  const StepHeightLibrary& library(int i) const { return libraries_.at(static_cast<std::size_t>(i)); }
  Gait gaitFor(double distance, double height, double mass, double& dtheta_plus) const;

 private:
  std::vector<double> masses_;
  std::vector<StepHeightLibrary> libraries_;
};

// Step-length libraries on a grid of design loads: masses (kg, increasing) x positions along the torso (m from the
// hip, increasing). Cell (i, j) is the library of the model with masses[i] at positions[j]; a cell of mass 0 is
// the unloaded model's library whatever the position. Stored as folders FOLDER/<cellName(m, d)>/rabbit_<L>.yaml.
class GaitGrid {
 public:
  // cells[i * positions.size() + j]. Throws rcbf::InputError on sizes, non-increasing axes or an empty cell.
  GaitGrid(std::vector<double> masses, std::vector<double> positions, std::vector<GaitLibrary> cells);
  // Reads every cell's gait files (rabbit_*.yaml) from `folder`; throws rcbf::InputError naming a missing
  // folder or a bad file.
  static GaitGrid load(const std::string& folder, std::vector<double> masses, std::vector<double> positions);
  // The folder name of a cell: "m0" for mass 0, else "m<mass>_d<position>" (shortest round-trip numbers).
  static std::string cellName(double mass, double position);

  const std::vector<double>& masses() const { return masses_; }
  const std::vector<double>& positions() const { return positions_; }
  const GaitLibrary& cell(int i, int j) const;
  // The bilinear blend over the grid cell around (mass, position) (clamped to the grid) of the four cells'
  // step-length blends for `distance`.
  Gait gaitFor(double distance, double mass, double position, double& dtheta_plus) const;

 private:
  std::vector<double> masses_, positions_;
  std::vector<GaitLibrary> cells_;
};

}  // namespace rcbf::walking
