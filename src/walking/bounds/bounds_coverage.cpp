// The coverage check of uncertainty bounds on held-out draws of the declared uncertainty set.
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/bounds/bounds_estimate.hpp"
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/config/uncertainty_set.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <optional>
#include <ostream>

namespace rcbf::walking {

std::vector<control::RowCoverage> boundsCoverage(const ExperimentConfig& config, const BoundsFile& bounds, int draws,
                                                 std::uint64_t seed, int stride, double cutoff, long* n_samples,
                                                 std::ostream* log) {
  if (draws < 1) throw std::invalid_argument("coverage draws: expected >= 1, got " + std::to_string(draws));
  if (stride < 1) throw std::invalid_argument("coverage stride: expected >= 1, got " + std::to_string(stride));
  const walking::Description desc = walking::loadModel(rcbf::resolveDataPath(config.model));
  const Rabbit nominal(desc, walking::Options{0.0, config.load_position, config.rotor_inertia});
  // The barrier of the step being evaluated (immutable: a new one per step); the first only sizes the models.
  std::shared_ptr<const FootstepStanceBarrier> barrier =
      std::make_shared<const FootstepStanceBarrier>(config.barriers, config.controller.gamma_b, kNominalStone);
  const RabbitControlSettings rs = rabbitControlSettings(config);
  Walker walker(config);
  walker.setBounds(bounds);
  RabbitControlModel probe(nominal, walker.gaits()[0].gait, rs);
  probe.addBarrier(barrier);
  control::SampleEstimator est(probe.dimensions());
  long total = 0;
  for (int k = 0; k < draws; ++k) {
    const std::uint64_t s = deriveSeed(seed, 7000 + static_cast<std::uint64_t>(k));
    const TruthDraw t = drawTruth(s, config);
    const Rabbit truth(desc, truthOptions(t, config));
    std::optional<Rabbit> mirror;
    if (t.link_errors.any()) {
      TruthDraw m = t;
      m.link_errors = t.link_errors.mirrored();
      mirror.emplace(desc, truthOptions(m, config));
    }
    WalkOptions o;
    o.controller = ControllerKind::Robust;
    o.load = t.load;
    o.load_position = t.load_position;
    o.link_errors = t.link_errors;
    o.seed = s;
    o.record = true;
    const WalkResult r = walker.walk(o);
    const double t_end = r.failure ? r.failure->t - cutoff : 1e300;
    for (const StepSamples& g : samplesByStep(r, t_end, stride)) {
      const int step = g.step;
      const std::vector<control::InputSample>& kept = g.samples;
      const double stance_x = g.stance_x;
      barrier = std::make_shared<const FootstepStanceBarrier>(config.barriers, config.controller.gamma_b,
                                                            stepWindow(r.terrain, step + 1, stance_x));
      const Gait& gait = r.step_gaits[static_cast<std::size_t>(step)];
      RabbitControlModel nom(nominal, gait, rs);
      nom.addBarrier(barrier);
      // The physical stance leg alternates: on odd steps the plant is the mirror (RabbitSystem).
      RabbitControlModel tru(mirror && step % 2 == 1 ? *mirror : truth, gait, rs);
      tru.addBarrier(barrier);
      est.add(nom, {&tru}, kept);
      total += static_cast<long>(kept.size());
    }
    if (log)
      *log << "coverage: draw " << k << ": load " << t.load << " kg at " << r.load_position << " m, link errors max "
           << t.link_errors.maxAbs() << ", " << r.landings.size() << " steps, "
           << (r.success ? "success" : toString(r.failure->reason)) << ", samples so far " << total << "\n";
  }
  std::vector<control::RowCoverage> rows = est.coverage(bounds.bounds);
  static const char* names[] = {"delta_H", "delta_G", "h1", "h2", "h3", "normal", "friction_fwd", "friction_back"};
  for (std::size_t j = 0; j < rows.size() && j < 8; ++j) rows[j].row = names[j];
  if (n_samples) *n_samples = total;
  return rows;
}

}  // namespace rcbf::walking
