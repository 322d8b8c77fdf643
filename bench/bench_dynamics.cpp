// Google Benchmark: planar mass matrix and bias forces of RABBIT against MuJoCo's mj_forward on the same robot.
#include "rcbf/walking/plant/mujoco_model.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <random>
#include <vector>

namespace {

using namespace rcbf;

struct States {
  std::vector<Eigen::VectorXd> q, v;
  States() {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int k = 0; k < 64; ++k) {
      Eigen::VectorXd a(7), b(7);
      for (int i = 0; i < 7; ++i) {
        a[i] = 1.5 * U(rng);
        b[i] = 3.0 * U(rng);
      }
      q.push_back(a);
      v.push_back(b);
    }
  }
};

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
