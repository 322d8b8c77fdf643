#pragma once
// A stand-in for a walk in campaign tests (header-only): the outcome is a fixed function of the draw, so the thread
// or shard it runs on does not matter. Include after rcbf/walking/batch/campaign.hpp.
#include "rcbf/walking/batch/campaign.hpp"
#include "rcbf/walking/plant/terrain.hpp"

#include <memory>
#include <string>

namespace rcbf::testing {

class FakeWorker : public walking::RunWorker {
 public:
  walking::RunRecord run(const walking::RunDraw& d, walking::ControllerKind controller) override {
    walking::RunRecord r;
    r.run = d.index;
    r.seed = d.seed;
    r.load = d.load;
    r.mean_step = walking::makeTerrain({}, d.seed).meanStepLength();
    r.controller = controller;
    const bool robust = controller == walking::ControllerKind::Robust;
    r.success = robust ? d.load < 14.0 : d.load < 6.0;
    r.reason = r.success ? "none" : (robust ? "friction" : "outside_stone");
    r.min_h1 = d.load * 0.1;
    r.sim_time = 1.0 / 3.0;
    return r;
  }
};

inline walking::WorkerFactory fakeWorkers() {
  return [] { return std::make_unique<FakeWorker>(); };
}

}  // namespace rcbf::testing
