// The walking controllers' QP in its two forms (config controller.viol_variables): the VIOL variables (eqs. 43, 48,
// 59) and the rows substituted into mu (eqs. 18-19, 14) give one torque at every state of a walk, and the same walk;
// and the walk's profile (WalkOptions::profile) only observes: the walk is the same bit for bit.
#include "../../common/data_root.hpp"
#include "rcbf/control/controller.hpp"
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace rcbf::walking;

ExperimentConfig config(bool viol, int stones) {
  ExperimentConfig cfg = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  cfg.terrain.stones = stones;
  cfg.controller.viol_variables = viol;
  return cfg;
}

WalkOptions options(ControllerKind kind) {
  WalkOptions o;
  o.controller = kind;
  o.load = 15.0;
  o.seed = 3;
  o.record = true;
  return o;
}

// At every state of a recorded walk, both forms of each QP (nominal and robust, on the step's control model) give
// the same torque to round-off: |du| <= 1e-9 N m against torques up to 150 N m.
TEST(QpForm, BothFormsGiveOneTorqueAtEveryStateOfAWalk) {
  const ExperimentConfig viol = config(true, 3), subst = config(false, 3);
  const std::vector<ControllerKind> kinds{ControllerKind::Nominal, ControllerKind::Robust};
  Walker wv(loadWalkSetup(viol, kinds)), ws(loadWalkSetup(subst, kinds));
  const WalkResult rec = wv.walk(options(ControllerKind::Robust));
  ASSERT_TRUE(rec.success);
  for (ControllerKind kind : kinds) {
    const ControllerSpec& a = wv.setup().controller(kind);
    const ControllerSpec& b = ws.setup().controller(kind);
    ASSERT_TRUE(a.settings.viol);
    ASSERT_FALSE(b.settings.viol);
    rcbf::control::Controller ca(a.dims, a.settings, a.bounds), cb(b.dims, b.settings, b.bounds);
    rcbf::control::AffineTerms terms(a.dims);
    double worst = 0.0, largest = 0.0;
    int step = -1;
    std::unique_ptr<RabbitControlModel> model;
    std::unique_ptr<rcbf::control::SystemData> data;
    for (const WalkSample& s : rec.trajectory) {
      if (s.step != step) {
        step = s.step;
        model = std::make_unique<RabbitControlModel>(wv.nominal(), rec.step_gaits[static_cast<std::size_t>(step)],
                                                     rabbitControlSettings(viol));
        model->addBarrier(std::make_shared<const FootstepStanceBarrier>(
            viol.barriers, viol.controller.gamma_b, stepWindow(rec.terrain, step + 1, s.stance_x)));
        data = model->createData();
      }
      model->evaluate(*data, Eigen::VectorXd(s.x), terms);
      const auto& ra = ca.compute(terms);
      const auto& rb = cb.compute(terms);
      ASSERT_EQ(ra.fallback, rcbf::control::Fallback::None);
      ASSERT_EQ(rb.fallback, rcbf::control::Fallback::None);
      worst = std::max(worst, (ra.u - rb.u).cwiseAbs().maxCoeff());
      largest = std::max(largest, ra.u.cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, 1e-9) << toString(kind);  // measured 5.6e-12 N m
    EXPECT_GT(largest, 10.0) << toString(kind);  // the torques compared are not all near zero
  }
}

// The same robust walk in the two forms: the same samples, the trajectories apart by round-off only.
TEST(QpForm, BothFormsWalkTheSameWalk) {
  Walker wv(config(true, 3)), ws(config(false, 3));
  const WalkResult a = wv.walk(options(ControllerKind::Robust)), b = ws.walk(options(ControllerKind::Robust));
  ASSERT_TRUE(a.success);
  ASSERT_TRUE(b.success);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  double dx = 0.0;
  for (std::size_t i = 0; i < a.trajectory.size(); ++i)
    dx = std::max(dx, (a.trajectory[i].x - b.trajectory[i].x).cwiseAbs().maxCoeff());
  EXPECT_LT(dx, 1e-9);  // measured 1.4e-12
}

// WalkOptions::profile observes the walk: states and torques are bit for bit those of the unprofiled walk; the
// parts are non-negative, one control time per sample, and the plant's counters are those of a walk of this length
// (Dormand-Prince: at least 6 flow evaluations per accepted step, at least one step per sample interval).
TEST(WalkProfile, ObservesOnlyAndCountsThePlantsWork) {
  Walker w(config(false, 3));
  WalkOptions o = options(ControllerKind::Robust);
  const WalkResult plain = w.walk(o);
  o.profile = true;
  const WalkResult prof = w.walk(o);
  ASSERT_EQ(plain.trajectory.size(), prof.trajectory.size());
  for (std::size_t i = 0; i < plain.trajectory.size(); ++i) {
    ASSERT_EQ(plain.trajectory[i].x, prof.trajectory[i].x) << i;
    ASSERT_EQ(plain.trajectory[i].u, prof.trajectory[i].u) << i;
  }
  EXPECT_EQ(plain.profile.samples, 0);
  const WalkProfile& p = prof.profile;
  EXPECT_EQ(p.samples, prof.control_steps);
  EXPECT_EQ(static_cast<long>(p.control_per_sample.size()), p.samples);
  for (double part : {p.read, p.policy, p.model, p.compute, p.plant, p.monitor, p.record, p.step}) EXPECT_GE(part, 0.0);
  EXPECT_LE(p.total(), prof.wall_time);
  EXPECT_LE(p.controller.total(), p.compute);
  EXPECT_GE(p.plant_work.steps, p.samples - 1);
  EXPECT_GE(p.plant_work.flow_evaluations, 6 * p.plant_work.steps);
  EXPECT_GE(p.plant_work.guard_evaluations, p.plant_work.steps);
}

}  // namespace
