#pragma once
// What `rcbf bench control` and its --parts mode share (src/bench/bench_control*.cpp): the benchmark's config, its
// walk (robust, 15 kg, seed 3, recorded), and that walk's states, each with the control model of its step.
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <memory>
#include <string>
#include <vector>

namespace rcbf::bench::detail {

// The config at `path`, or config/experiment.yaml when it is empty.
inline walking::ExperimentConfig benchConfig(const std::string& path) {
  return walking::loadExperimentConfig(path.empty() ? rcbf::resolveDataPath("config/experiment.yaml") : path);
}

// The benchmark walk: robust (B), 15 kg, terrain seed 3, recorded.
inline walking::WalkOptions benchWalk() {
  walking::WalkOptions o;
  o.controller = walking::ControllerKind::Robust;
  o.load = 15.0;
  o.seed = 3;
  o.record = true;
  return o;
}

// The recorded states, each with the control model of its step (the step's library gait and footstep barrier,
// the nominal stone after the last step) and that model's data.
struct RecordedStates {
  std::vector<walking::Vec10> x;
  std::vector<int> model;  // index into models and data
  std::vector<std::unique_ptr<walking::RabbitControlModel>> models;
  std::vector<std::unique_ptr<control::SystemData>> data;
};

inline RecordedStates recordedStates(const walking::ExperimentConfig& cfg, const walking::Walker& walker,
                                     const walking::WalkResult& rec) {
  using namespace walking;
  RecordedStates s;
  const RabbitControlSettings rs = rabbitControlSettings(cfg);
  int step = -1;
  for (const auto& smp : rec.trajectory) {
    if (smp.step != step) {
      step = smp.step;
      const FootstepWindow w = step + 1 <= rec.terrain.steps() ? stepWindow(rec.terrain, step + 1, smp.stance_x)
                                                              : kNominalStone;
      const auto& g = walker.gaits()[static_cast<std::size_t>(smp.gait)].gait;
      s.models.push_back(std::make_unique<RabbitControlModel>(walker.nominal(), g, rs));
      s.models.back()->addBarrier(
          std::make_shared<const FootstepStanceBarrier>(cfg.barriers, cfg.controller.gamma_b, w));
      s.data.push_back(s.models.back()->createData());
    }
    s.x.push_back(smp.x);
    s.model.push_back(static_cast<int>(s.models.size()) - 1);
  }
  return s;
}

}  // namespace rcbf::bench::detail
