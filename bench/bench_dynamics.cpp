// Google Benchmark: planar mass matrix and bias forces of RABBIT against MuJoCo's mj_forward on the same robot, on
// the random states of `rcbf bench dynamics` (rcbf::bench::DynamicsStates, src/bench/bench_dynamics.cpp).
#include "rcbf/bench/bench.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/plant/mujoco_model.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <system_error>
#include <vector>

namespace {

using namespace rcbf;

using States = bench::DynamicsStates;

// The data folder (the default model): the checkout above this program (build/bench/bench_dynamics), as the CLI finds
// it; the library reads no environment variable.
const bool kDataRootSet = [] {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
    if (const auto root = findDataRoot(exe.parent_path())) setDataRoot(*root);
  return true;
}();

void BM_OursMassMatrixAndBias(benchmark::State& state) {
  const model::Planar p = walking::makeBiped(walking::loadModel(walking::defaultModelPath()));
  model::Workspace ws(p);
  const States s;
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model::massMatrix(p, ws, s.q[k]).data());
    benchmark::DoNotOptimize(model::biasForces(p, ws, s.q[k], s.v[k]).data());
    k = (k + 1) % s.q.size();
  }
}
BENCHMARK(BM_OursMassMatrixAndBias);

void BM_MujocoForward(benchmark::State& state) {
  walking::MujocoRabbitModel mj(walking::loadModel(walking::defaultModelPath()));
  const States s;
  std::size_t k = 0;
  for (auto _ : state) {
    for (int i = 0; i < 7; ++i) {
      mj.data()->qpos[i] = s.q[k][i];
      mj.data()->qvel[i] = s.v[k][i];
    }
    mj_forward(mj.model(), mj.data());
    benchmark::DoNotOptimize(mj.data()->qfrc_bias);
    k = (k + 1) % s.q.size();
  }
}
BENCHMARK(BM_MujocoForward);

void BM_RabbitPinnedDynamics(benchmark::State& state) {
  const walking::Rabbit r = walking::Rabbit::load(walking::defaultModelPath());
  walking::RabbitWorkspace ws(r);
  const walking::Vec5 q = walking::Vec5::LinSpaced(-0.3, 0.4), dq = walking::Vec5::LinSpaced(1.0, -1.0);
  for (auto _ : state) {
    walking::pinnedDynamics(r, ws, q, dq);
    benchmark::DoNotOptimize(ws.D.data());
  }
}
BENCHMARK(BM_RabbitPinnedDynamics);

}  // namespace
