#pragma once
// Building gait libraries (docs/gait.md "Gait library", "Gait grid", "Stepping stones at different heights"): the
// step-length library of one model (the paper's experiment tracks, per step, the blend of the library gaits around
// the distance to the next stone), the grid of such libraries over torso loads (the adaptive controller's
// `gaits/grid`) and the library over step length x step height (staircase-periodic gaits, gait_optimizer.hpp,
// blended by StepHeightLibrary). Each gait is optimised by
// optimizeGait, warm-started from its neighbour's solution (continuation), written as a gait file and re-read to
// start the next one. The functions never print: progress goes to the callbacks.
#include "rcbf/walking/gait/gait_optimizer.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rcbf::walking {

// The step lengths of a library: first + spacing k, k = 0..count-1 (m). The default is the paper's 0.30..0.60 m.
struct StepGrid {
  double first = 0.30;
  double spacing = 0.05;
  int count = 7;
  double length(int k) const { return first + spacing * k; }
  // The index whose length is closest to `length` (the first on a tie): where a continuation starts.
  int closest(double length) const;
  // Throws rcbf::InputError naming the field (first > 0, spacing > 0, count >= 1).
  void validate() const;
};

// The step heights of a library over step length x step height: first + spacing k, k = 0..count-1 (m), rounded to
// 1e-9 m (so that 0.15 is the double nearest 0.15); one of them must be 0 (the flat gaits the continuation starts
// from).
struct HeightGrid {
  double first = -0.20;
  double spacing = 0.05;
  int count = 9;
  double height(int k) const;
  // The index of the height 0; -1 when none.
  int flat() const;
  // Throws rcbf::InputError naming the field (spacing > 0, count >= 1, a height 0 among them).
  void validate() const;
};

// The default load grid of `rcbf gait grid` (the adaptive controller's gaits/grid): masses (kg) x positions along
// the torso from the hip (m), each cell a step-length library of `steps`.
struct GaitGridSpec {
  std::vector<double> masses{0, 5, 10, 15, 20};
  std::vector<double> positions{0, 0.21, 0.42, 0.63};
  StepGrid steps;
};

// The file name of a library gait: "rabbit_0.45.yaml" (two decimals), with a step height other than 0
// "rabbit_0.45_+0.10.yaml" (signed, two decimals).
std::string libraryFileName(double step_length, double step_height = 0.0);

// What is common to every gait of a build.
struct GaitLibraryJob {
  GaitOptimizerSettings design;  // step_length, step_height and initial are set per gait
  std::string model_file;        // recorded in each gait file (relative to the data folder when inside it)
  std::string command;           // recorded as the start of each file's `command`; the gait's step, degree and
                                 // warm start are appended in parentheses
  // A library folder (e.g. a neighbouring design load's) whose gait of the same (L, dh) is one more start for a
  // step-height gait infeasible from the starts of buildHeightGaitLibrary; empty: none.
  std::string fallback_folder;
};

// One gait as built: its file, the optimiser's summary and the file's properties.
struct BuiltGait {
  std::string path;
  double step_length = 0.0, step_height = 0.0;
  bool feasible = false;
  double max_violation = 0.0;
  double objective = 0.0;
  int evaluations = 0;
  double seconds = 0.0;
  std::string started_from;      // "" = the built-in initial guess
  GaitProperties properties;
  std::vector<ConstraintValue> constraints;  // worst row of each group (optimizeGait)
};

// Progress of a build: `line` gets the optimiser's progress lines and one line per cell of a grid (may be
// empty); `gait` gets each gait once it is written (may be empty).
struct GaitBuildProgress {
  std::function<void(const std::string&)> line;
  std::function<void(const BuiltGait&)> gait;
};

// The step-length library of `rabbit` into `dir` (created): from the gait closest to 0.45 m outwards, each gait
// from its neighbour's solution, the first from the built-in initial guess; or, for k with initial[k] set, from
// initial[k] (e.g. the same step length of a neighbouring load); a gait that ends infeasible is optimised once
// more from where the optimiser stopped (every build of this file does so). Returns the gaits in the order built.
std::vector<BuiltGait> buildGaitLibrary(const Rabbit& rabbit, const GaitLibraryJob& job, const StepGrid& steps,
                                        const std::string& dir, const GaitBuildProgress& progress = {},
                                        const std::vector<std::optional<Eigen::VectorXd>>& initial = {});

// The load grid: for each position, the cells in increasing mass, each gait started from the same step length of
// the cell one mass below (the mass-0 cell, the unloaded model, is built once into FOLDER/m0). Each cell's model is
// the model file `model_path` with the cell's load. `command` of each cell is job.command + " (load M kg at D m)".
// Throws rcbf::InputError for non-increasing or negative axes.
std::vector<BuiltGait> buildGaitGrid(const std::string& model_path, const GaitLibraryJob& job,
                                     const GaitGridSpec& grid, const std::string& dir,
                                     const GaitBuildProgress& progress = {});

// The library over step length x step height into `dir`: first the flat gaits (height 0, as buildGaitLibrary),
// then for each step length the heights outwards from 0, up and down, each from the neighbouring height's solution
// of the same step length. A gait the optimiser cannot make feasible from there starts once more from the same
// height one step length shorter (when that one is a library gait), then from job.fallback_folder's gait of the
// same (L, dh) (when there is one), and after all others once more from the same height one step length longer;
// if it is still infeasible, it is moved to
// DIR/infeasible/ (its file keeps the failing numbers) and the next height starts from the last feasible one.
// Returns the gaits in the order built.
std::vector<BuiltGait> buildHeightGaitLibrary(const Rabbit& rabbit, const GaitLibraryJob& job, const StepGrid& steps,
                                              const HeightGrid& heights, const std::string& dir,
                                              const GaitBuildProgress& progress = {});

// The adaptive controller's step-height grid (gait_library.hpp StepHeightGrid) into `dir`: for each of `masses` (kg,
// increasing) at `position` (m from the hip; none: the torso COM) the step-height library
// DIR/<StepHeightGrid::cellName(mass)> of buildHeightGaitLibrary; the mass in the middle of the list first, then
// outwards, each with the neighbouring mass towards the middle as its fallback folder (job.fallback_folder is
// replaced). Throws rcbf::InputError on an empty or non-increasing mass list or a mass outside [0, 100] kg.
std::vector<BuiltGait> buildStepHeightGrid(const std::string& model_path, const GaitLibraryJob& job,
                                           const StepGrid& steps, const HeightGrid& heights,
                                           const std::vector<double>& masses, std::optional<double> position,
                                           const std::string& dir, const GaitBuildProgress& progress = {});

// The feasibility table of a build (one row a gait, sorted by step height then length): step length and height
// (m), max |u| (N m) against the torque limit, min N / (m g), max |F/N|, the optimiser's max violation and whether it
// met every constraint, and the time; columns separated by spaces, a header line first.
std::string feasibilityTable(const std::vector<BuiltGait>& gaits, const GaitOptimizerSettings& design);

}  // namespace rcbf::walking
