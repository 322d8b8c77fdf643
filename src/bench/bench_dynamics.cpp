// `rcbf bench dynamics`: medians (us) of our planar mass matrix + bias forces and of MuJoCo's mj_forward on the
// same robot (the 7-DOF floating RABBIT), measured in the same run, plus RABBIT's stance-phase quantities, plus one
// MuJoCo plant advance (1 ms with contact, mujoco_plant.hpp).
// One JSON object (the CLI prints it). Method: 64 random states cycled through so nothing is cached; each sample is
// the mean of `calls` calls; the median over `samples` samples is reported.
#include "rcbf/bench/bench.hpp"

#include "rcbf/walking/plant/mujoco_model.hpp"
#include "rcbf/version.hpp"
#include "rcbf/walking/plant/mujoco_plant.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <mujoco/mujoco.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

// Median over `samples` of the mean time (us) of `calls` calls of f(i), i cycling over the states.
template <class F>
double medianUs(int samples, int calls, int states, F&& f) {
  std::vector<double> t(static_cast<std::size_t>(samples));
  for (int s = 0; s < samples; ++s) {
    const auto t0 = Clock::now();
    for (int c = 0; c < calls; ++c) f(c % states);
    t[static_cast<std::size_t>(s)] = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / calls;
  }
  std::nth_element(t.begin(), t.begin() + samples / 2, t.end());
  return t[static_cast<std::size_t>(samples / 2)];
}

}  // namespace

namespace rcbf::bench {

// The states of one mt19937 (seed 1) stream, in this order per state: q and v interleaved, then x, then u.
DynamicsStates::DynamicsStates(int count)
    : q(static_cast<std::size_t>(count), Eigen::VectorXd(7)), v(static_cast<std::size_t>(count), Eigen::VectorXd(7)),
      x(static_cast<std::size_t>(count)), u(static_cast<std::size_t>(count)) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (std::size_t k = 0; k < q.size(); ++k) {
    for (int i = 0; i < 7; ++i) {
      q[k][i] = 1.5 * U(rng);
      v[k][i] = 3.0 * U(rng);
    }
    for (int i = 0; i < 10; ++i) x[k][i] = (i < 5 ? 1.0 : 2.0) * U(rng);
    for (int i = 0; i < 4; ++i) u[k][i] = 100.0 * U(rng);
  }
}

nlohmann::json benchDynamics(const DynamicsBenchSettings& s) {
  const walking::Description d = walking::loadModel(s.model.empty() ? walking::defaultModelPath() : s.model);
  walking::Options o;
  o.load_mass = s.load;
  o.rotor_inertia = s.rotor_inertia;
  const walking::Rabbit rabbit(d, o);
  walking::RabbitWorkspace ws(rabbit);
  walking::MujocoRabbitModel mj(d, o);
  constexpr int kStates = 64;
  const DynamicsStates states(kStates);
  const auto &q = states.q, &v = states.v;
  const auto& x = states.x;
  const auto& u = states.u;
  double sink = 0.0;
  const model::Planar& p = rabbit.floating();
  const int S = s.samples, C = s.calls;
  const double ours = medianUs(S, C, kStates, [&](int k) {
    sink += model::massMatrix(p, ws.floating, q[k])(3, 3);
    sink += model::biasForces(p, ws.floating, q[k], v[k])[3];
  });
  const double ours_M = medianUs(S, C, kStates, [&](int k) { sink += model::massMatrix(p, ws.floating, q[k])(3, 3); });
  const double ours_h =
      medianUs(S, C, kStates, [&](int k) { sink += model::biasForces(p, ws.floating, q[k], v[k])[3]; });
  mjModel* m = mj.model();
  mjData* md = mj.data();
  const double mujoco = medianUs(S, C, kStates, [&](int k) {
    for (int i = 0; i < 7; ++i) {
      md->qpos[i] = q[k][i];
      md->qvel[i] = v[k][i];
    }
    mj_forward(m, md);
    sink += md->qfrc_bias[3];
  });
  const double pinned = medianUs(S, C, kStates, [&](int k) {
    walking::pinnedDynamics(rabbit, ws, x[k].head<5>(), x[k].tail<5>());
    sink += ws.D(0, 0) + ws.H[0];
  });
  const double accel = medianUs(S, C, kStates, [&](int k) { sink += walking::acceleration(rabbit, ws, x[k], u[k])[0]; });
  const double swing = medianUs(S, C, kStates, [&](int k) { sink += walking::swingFoot(rabbit, ws, x[k]).Jdot_dq[0]; });
  const double grf = medianUs(S, C, kStates, [&](int k) { sink += walking::groundReaction(rabbit, ws, x[k]).b[1]; });
  const double impact = medianUs(S, C, kStates, [&](int k) { sink += walking::impactMap(rabbit, ws, x[k]).impulse[1]; });
  nlohmann::json j;
  j["benchmark"] = "dynamics";
  j["rcbf"] = std::string(kVersion) + " (" + kGitDescribe + ")";
  j["mujoco_version"] = mj_version();
  j["robot"] = d.name + " floating base, nv = 7";
  j["options"] = {{"load_mass_kg", o.load_mass}, {"rotor_inertia", o.rotor_inertia}};
  j["method"] = {{"states", kStates}, {"samples", S}, {"calls_per_sample", C}, {"statistic", "median of sample means"}};
  j["ours_mass_matrix_plus_bias_us"] = ours;
  j["ours_mass_matrix_us"] = ours_M;
  j["ours_bias_forces_us"] = ours_h;
  j["mujoco_mj_forward_us"] = mujoco;
  j["speedup_vs_mujoco"] = mujoco / ours;
  j["rabbit_us"] = {{"pinned_dynamics_D_H", pinned}, {"acceleration", accel}, {"swing_foot", swing},
                    {"ground_reaction_affine", grf}, {"impact_map", impact}};
  // The MuJoCo plant (default settings): one advance() = 1 ms of MuJoCo with the torques held, with both feet
  // down (bent knees, tibias vertical, 2 contacts) and on one foot (swing foot lifted, 1 contact); the pinned
  // model's gravity torques, re-reset every 200 calls so the robot never falls far.
  walking::MujocoPlant plant(rabbit);
  auto plantUs = [&](const walking::Vec10& x0) {
    walking::pinnedDynamics(rabbit, ws, x0.head<5>(), walking::Vec5::Zero());
    const walking::Vec4 ug = ws.H.head<4>();
    plant.reset(x0, 1, plant.groundedFoot(x0, 0.0));
    return medianUs(S, std::max(1, C / 10), 200, [&](int k) {
      if (k == 0) plant.reset(x0, 1, plant.groundedFoot(x0, 0.0));
      sink += plant.advance(ug, 1e-3).x[0];
    });
  };
  walking::Vec10 two = walking::Vec10::Zero();
  two << 0.3, -0.3, -0.3, 0.3, 0.0, 0, 0, 0, 0, 0;
  walking::Vec10 one = two;
  one[walking::kQ42] = 0.9;
  const double plant_two = plantUs(two), plant_one = plantUs(one);
  j["mujoco_plant"] = {{"settings", "defaults (docs/mujoco.md)"},
                       {"substeps_per_ms", plant.substeps(1e-3)},
                       {"advance_1ms_two_feet_us", plant_two},
                       {"advance_1ms_one_foot_us", plant_one},
                       {"realtime_factor_two_feet", 1000.0 / plant_two},
                       {"realtime_factor_one_foot", 1000.0 / plant_one}};
  j["checksum"] = sink;
  return j;
}

}  // namespace rcbf::bench
