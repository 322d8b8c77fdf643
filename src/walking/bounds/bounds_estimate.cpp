// Uncertainty bounds of the stepping-stone experiment: estimation over walking states.
#include "rcbf/walking/bounds/bounds_estimate.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/core/yaml_read.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/version.hpp"
#include "rcbf/walking/walk/walk.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"
#include "rcbf/walking/config/uncertainty_set.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace rcbf::walking {

void BoundsSettings::validate() const {
  if (!(load_max > 0 && load_max <= kLoadMassMax))
    throw rcbf::InputError("--load-max: expected a value in (0, 100] kg, got " + std::to_string(load_max));
  if (load_steps < 1 || load_steps > 100)
    throw rcbf::InputError("--load-steps: expected 1..100, got " + std::to_string(load_steps));
  if (!(margin >= 1.0 && margin <= 10.0))
    throw rcbf::InputError("--margin: expected a value in [1, 10], got " + std::to_string(margin));
  if (walks_per_load < 1 || walks_per_load > 100)
    throw rcbf::InputError("--walks: expected 1..100, got " + std::to_string(walks_per_load));
  if (!(cutoff >= 0.0 && cutoff < 5.0))
    throw rcbf::InputError("bounds cutoff: expected a value in [0, 5) s, got " + std::to_string(cutoff));
  if (state_stride < 1) throw rcbf::InputError("--stride: expected >= 1, got " + std::to_string(state_stride));
  if (!(max_delta2 >= 0.0 && max_delta2 < 1.0))
    throw rcbf::InputError("--max-delta2: expected a value in [0, 1), got " + std::to_string(max_delta2));
  if (position_steps < 2 || position_steps > 50)
    throw rcbf::InputError("--position-steps: expected 2..50, got " + std::to_string(position_steps));
  if (set_draws < 0 || set_draws > 1000)
    throw rcbf::InputError("--set-draws: expected 0..1000, got " + std::to_string(set_draws));
  if (coverage_draws < 0 || coverage_draws > 10000)
    throw rcbf::InputError("--coverage-draws: expected 0..10000, got " + std::to_string(coverage_draws));
  if (robust_passes < 0 || robust_passes > 10)
    throw rcbf::InputError("--robust-passes: expected 0..10, got " + std::to_string(robust_passes));
}

namespace {

void maxInto(control::UncertaintyBounds& acc, const control::UncertaintyBounds& b) {
  acc.delta_H_max = std::max(acc.delta_H_max, b.delta_H_max);
  acc.delta_G_max = std::max(acc.delta_G_max, b.delta_G_max);
  acc.barrier_delta1 = acc.barrier_delta1.cwiseMax(b.barrier_delta1);
  acc.barrier_delta2 = acc.barrier_delta2.cwiseMax(b.barrier_delta2);
  acc.constraint_delta1 = acc.constraint_delta1.cwiseMax(b.constraint_delta1);
  acc.constraint_delta2 = acc.constraint_delta2.cwiseMax(b.constraint_delta2);
}

}  // namespace

std::vector<StepSamples> samplesByStep(const WalkResult& r, double t_end, int stride) {
  std::vector<StepSamples> out;
  std::size_t i = 0;
  while (i < r.trajectory.size() && r.trajectory[i].t <= t_end) {
    StepSamples g;
    g.step = r.trajectory[i].step;
    g.stance_x = r.trajectory[i].stance_x;
    for (; i < r.trajectory.size() && r.trajectory[i].step == g.step && r.trajectory[i].t <= t_end; ++i)
      if (i % static_cast<std::size_t>(stride) == 0) {
        const WalkSample& w = r.trajectory[i];
        // With the sensing model: the controller's view and command, and the plant's state and torque (InputSample).
        if (r.sensing.on)
          g.samples.push_back({w.x_read, w.u_command, w.x, w.u});
        else
          g.samples.push_back({w.x, w.u, {}, {}});
      }
    if (g.samples.empty() || g.step + 1 > r.terrain.steps() || g.step >= static_cast<int>(r.step_gaits.size()))
      continue;
    out.push_back(std::move(g));
  }
  return out;
}

BoundsFile estimateRabbitBounds(const ExperimentConfig& config, const BoundsSettings& settings, std::ostream* log) {
  settings.validate();
  const walking::Description desc = walking::loadModel(rcbf::resolveDataPath(config.model));
  const Rabbit nominal(desc, walking::Options{0.0, config.load_position, config.rotor_inertia});
  std::vector<double> loads;
  for (int i = 0; i <= settings.load_steps; ++i) loads.push_back(settings.load_max * i / settings.load_steps);
  // The walked truths: the paper's family (the load grid at the config's position) or, for a set that declares
  // more, the load grid x a position grid with a link draw each, plus random draws of the whole set.
  const bool beyond = config.load_position_max.has_value() || config.link_errors.any();
  std::vector<TruthDraw> fit;
  if (!beyond) {
    for (double l : loads) fit.push_back({l, config.load_position, {}, {}});
  } else {
    std::vector<std::optional<double>> positions{config.load_position};
    if (config.load_position_max) {
      positions.clear();
      const double lo = *config.load_position, hi = *config.load_position_max;
      const int n = std::max(1, settings.position_steps - 1);
      for (int i = 0; i <= n; ++i) positions.emplace_back(lo + (hi - lo) * i / n);
    }
    std::uint64_t k = 0;
    for (double l : loads)
      for (const auto& p : positions) {
        TruthDraw t{l, p, {}, {}};
        if (config.link_errors.any()) t.link_errors = drawTruth(deriveSeed(settings.seed, 5000 + k), config).link_errors;
        ++k;
        fit.push_back(t);
      }
    for (int i = 0; i < settings.set_draws; ++i)
      fit.push_back(drawTruth(deriveSeed(settings.seed, 6000 + static_cast<std::uint64_t>(i)), config));
  }
  // The family every sample is evaluated on: each walked truth, and the mirror of an asymmetric one (its legs
  // take turns as the stance leg).
  std::vector<Rabbit> truths;
  for (const auto& t : fit) {
    truths.emplace_back(desc, truthOptions(t, config));
    if (t.link_errors.any()) {
      TruthDraw m = t;
      m.link_errors = t.link_errors.mirrored();
      truths.emplace_back(desc, truthOptions(m, config));
    }
  }

  // Each step of a walk is evaluated on the gait it tracked and its barrier window.
  // The barrier of the step being evaluated (immutable: a new one per step); the first only sizes the models.
  std::shared_ptr<const FootstepStanceBarrier> barrier =
      std::make_shared<const FootstepStanceBarrier>(config.barriers, config.controller.gamma_b, kNominalStone);
  const RabbitControlSettings rs = rabbitControlSettings(config);
  Walker walker(config);
  // With the sensing model (config sensing:) the first pass walks read the plant's state (their controllers are not
  // the ones the bounds are for, and their falls under sensing errors would only widen the bounds): the robust
  // passes walk with the sensing model, so the fit sees its estimation and actuation errors (samplesByStep).
  ExperimentConfig exact_config = config;
  exact_config.sensing = SensingSettings{};
  Walker exact(exact_config);
  struct Family {
    std::unique_ptr<RabbitControlModel> nominal;
    std::vector<std::unique_ptr<RabbitControlModel>> truths;
    std::vector<const control::AffineSystem*> pointers;
  };
  auto family = [&](const Gait& gait) {
    Family f;
    f.nominal = std::make_unique<RabbitControlModel>(nominal, gait, rs);
    f.nominal->addBarrier(barrier);
    for (const auto& t : truths) {
      f.truths.push_back(std::make_unique<RabbitControlModel>(t, gait, rs));
      f.truths.back()->addBarrier(barrier);
      f.pointers.push_back(f.truths.back().get());
    }
    return f;
  };
  const control::Dimensions dims = family(walker.gaits()[0].gait).nominal->dimensions();

  // Projection method (control::estimateUncertainty): the off-axis part bounded over a torque box.
  control::EstimatorSettings es;
  es.margin = 1.0;
  es.u_min = Eigen::VectorXd::Constant(kNu, -config.controller.torque_limit);
  es.u_max = Eigen::VectorXd::Constant(kNu, config.controller.torque_limit);
  if (settings.observed_torque_box) {
    es.u_min.setZero();
    es.u_max.setZero();
  }
  control::UncertaintyBounds raw = control::UncertaintyBounds::zero(dims);
  // Sample method (control::SampleEstimator): fitted to the (state, torque) pairs of the walks.
  control::SampleEstimator samples(dims);
  int n_states = 0;

  auto collect = [&](ControllerKind kind, Walker& walker) {
    for (const TruthDraw& truth : fit) {
      const double load = truth.load;
      for (int w = 0; w < settings.walks_per_load; ++w) {
        WalkOptions o;
        o.controller = kind;
        o.load = load;
        o.load_position = truth.load_position;
        o.link_errors = truth.link_errors;
        o.seed = settings.seed + static_cast<std::uint64_t>(w);
        o.record = true;
        const WalkResult r = walker.walk(o);
        // States of walking, not of falling: drop the last settings.cutoff seconds before a failure.
        const double t_end = r.failure ? r.failure->t - settings.cutoff : 1e300;
        if (settings.observed_torque_box) {
          // The box of torques the walks actually used (before the cutoff), instead of the full +-torque_limit.
          for (const auto& smp : r.trajectory)
            if (smp.t <= t_end) es.u_max = es.u_max.cwiseMax(smp.u.cwiseAbs());
          es.u_min = -es.u_max;
        }
        for (const StepSamples& g : samplesByStep(r, t_end, settings.state_stride)) {
          const int step = g.step;
          const std::vector<control::InputSample>& kept = g.samples;
          const double stance_x = g.stance_x;
          barrier = std::make_shared<const FootstepStanceBarrier>(config.barriers, config.controller.gamma_b,
                                                                stepWindow(r.terrain, step + 1, stance_x));
          const Family f = family(r.step_gaits[static_cast<std::size_t>(step)]);
          if (settings.method == BoundsMethod::Samples) {
            samples.add(*f.nominal, f.pointers, kept);
          } else {
            std::vector<Eigen::VectorXd> states;
            for (const auto& k : kept) states.push_back(k.x);
            maxInto(raw, control::estimateUncertainty(*f.nominal, f.pointers, states, es).raw);
          }
          n_states += static_cast<int>(kept.size());
        }
        if (log)
          *log << "bounds: " << toString(kind) << " walk, load " << load << " kg at " << r.load_position
               << " m, link errors max " << truth.link_errors.maxAbs() << ", seed " << o.seed << ": "
               << r.landings.size() << " steps, " << (r.success ? "success" : toString(r.failure->reason))
               << ", samples so far " << n_states << "\n";
      }
    }
  };
  BoundsFile f;
  auto update = [&] {
    if (settings.method == BoundsMethod::Samples) {
      control::SampleEstimatorSettings ss;
      ss.margin = settings.margin;
      ss.max_delta2 = settings.max_delta2;
      ss.one_sided = !settings.two_sided;
      const control::UncertaintyEstimate e = samples.estimate(ss);
      f.raw = e.raw;
      f.bounds = e.bounds;
    } else {
      f.raw = raw;
      f.bounds = control::scaled(raw, settings.margin);
    }
    f.raw.margin = 1.0;
    f.margin = settings.margin;
    walker.setBounds(f);
  };
  // Pass 1: the controllers that need no bounds file; then the robust controller with the bounds so far.
  const std::vector<ControllerKind> first = {ControllerKind::Clf, ControllerKind::Nominal};
  for (ControllerKind k : first) collect(k, exact);
  update();
  for (int pass = 0; pass < settings.robust_passes; ++pass) {
    collect(ControllerKind::Robust, walker);
    update();
  }
  f.load_max = settings.load_max;
  f.loads = loads;
  f.load_position = config.load_position ? std::to_string(*config.load_position) : "torso_com";
  if (config.load_position_max)
    f.load_position = "U[" + std::to_string(*config.load_position) + ", " + std::to_string(*config.load_position_max) + "]";
  f.link_errors = config.link_errors;
  f.n_truths = static_cast<int>(truths.size());
  f.n_states = n_states;
  f.version = std::string(kVersion) + " (" + kGitDescribe + ")";
  f.qp_kernel = qp::toString(qp::autoKernel());
  std::ostringstream m;
  m << (settings.method == BoundsMethod::Samples
            ? std::string("control::SampleEstimator (eqs. 24, 49-51): CLF bounds at every sample, row bounds "
                          "(Delta_1, Delta_2) fitted so that ") +
                  (settings.two_sided ? "|true - nominal row|" : "the worsening part of (true - nominal row)") +
                  " <= Delta_1 + Delta_2 |nominal row| at every (state, torque) sample with the least tightening "
                  "Delta_1 / (1 - Delta_2), Delta_2 <= " + std::to_string(settings.max_delta2)
            : std::string("control::estimateUncertainty (eqs. 24, 49-51), projection split, the off-axis part "
                          "bounded over ") +
                  (settings.observed_torque_box ? "the box of torques used by the walks" : "the full torque box"))
    << "; between the nominal 32 kg model and loaded models (" << loads.size() << " loads 0.." << settings.load_max
    << " kg at the torso, position " << f.load_position;
  if (beyond)
    m << " on a grid of " << (config.load_position_max ? std::max(2, settings.position_steps) : 1)
      << " positions, link errors U[-e, e] with e = (mass " << config.link_errors.mass << ", inertia "
      << config.link_errors.inertia << ", com " << config.link_errors.com << ") drawn per truth, plus "
      << settings.set_draws << " random draws of the set; " << truths.size()
      << " truths with the mirrors of the asymmetric ones";
  m << ") over " << n_states << " samples (every "
    << settings.state_stride << "th control sample) of walks with the CLF-QP and the CBF-CLF-QP, then "
    << settings.robust_passes << " pass(es) of the robust CBF-CLF-QP with the bounds so far; the last "
    << settings.cutoff << " s before a failure left out (" << settings.walks_per_load
    << " terrains per load, seeds from " << settings.seed << "); each step on its own gait and barrier window; margin "
    << settings.margin;
  f.method = m.str();
  if (settings.coverage_draws > 0) {
    f.coverage_draws = settings.coverage_draws;
    f.coverage = boundsCoverage(config, f, settings.coverage_draws, settings.seed, settings.state_stride,
                                settings.cutoff, &f.coverage_samples, log);
  }
  return f;
}

}  // namespace rcbf::walking
