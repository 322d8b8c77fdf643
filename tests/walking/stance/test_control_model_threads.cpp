// Model / Data: one RabbitControlModel (contact rows and the footstep barriers), shared as shared_ptr<const>, is
// evaluated from two threads at once, each with its own data, over 2000 states each (different per thread); every
// member of AffineTerms equals, bit for bit, the single-threaded evaluation of the same states. Data that another
// model (or a model before its last addBarrier) created is rejected.
#include "../../common/data_root.hpp"
#include "rcbf/control/controller.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <latch>
#include <memory>
#include <thread>
#include <vector>

namespace {

using namespace rcbf::walking;
using rcbf::control::AffineTerms;

constexpr int kStates = 2000;

// States along the gait's phase range, off the zero dynamics surface (joint offsets up to 0.03 rad, velocity
// offsets up to 0.3 rad/s); `variant` gives a different set of states.
std::vector<Eigen::VectorXd> statesAlongGait(const Gait& gait, int variant) {
  std::vector<Eigen::VectorXd> xs;
  for (int k = 0; k < kStates; ++k) {
    const double s = (k + 0.5 + 0.25 * variant) / kStates;
    const double theta = gait.phase.theta_plus + s * gait.phase.range();
    const double dtheta = 1.0 + 0.3 * std::sin(0.37 * k + variant);
    Vec10 x = surfaceState(gait, theta, dtheta);
    for (int i = 0; i < kNq; ++i) {
      x(i) += 0.03 * std::sin(1.7 * k + 2.3 * i + variant);
      x(kNq + i) += 0.3 * std::cos(0.9 * k + 1.1 * i + 3.0 * variant);
    }
    xs.emplace_back(x);
  }
  return xs;
}

std::vector<AffineTerms> evaluateAll(const RabbitControlModel& model, const std::vector<Eigen::VectorXd>& xs) {
  const auto data = model.createData();
  std::vector<AffineTerms> out(xs.size(), AffineTerms(model.dimensions()));
  for (std::size_t k = 0; k < xs.size(); ++k) model.evaluate(*data, xs[k], out[k]);
  return out;
}

template <class M>
bool same(const M& a, const M& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
}

// Number of states at which a member differs in any bit (sizes included).
int mismatches(const std::vector<AffineTerms>& a, const std::vector<AffineTerms>& b) {
  int n = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const AffineTerms& s = a[k];
    const AffineTerms& t = b[k];
    const bool ok = same(s.y, t.y) && same(s.dy, t.dy) && same(s.Lf2y, t.Lf2y) && same(s.LgLfy, t.LgLfy) &&
                    same(s.h, t.h) && same(s.Lfh, t.Lfh) && same(s.Lgh, t.Lgh) && same(s.Acu, t.Acu) &&
                    same(s.bcu, t.bcu);
    n += ok ? 0 : 1;
  }
  return n;
}

TEST(ControlModelThreads, OneSharedModelFromTwoThreadsEqualsOneThreadBitForBit) {
  const Rabbit rabbit = Rabbit::load(defaultModelPath());
  const GaitFile gait = loadGait(defaultGaitPath());
  auto built = std::make_shared<RabbitControlModel>(rabbit, gait.gait);
  built->addBarrier(std::make_shared<const FootstepStanceBarrier>(FootstepBarrierShape{}, 10.0, FootstepWindow{0.40, 0.50}));
  const std::shared_ptr<const RabbitControlModel> model = built;
  const rcbf::control::Dimensions d = model->dimensions();
  ASSERT_EQ(d.n_barriers, 3);
  ASSERT_EQ(d.n_constraints, 3);

  const std::vector<Eigen::VectorXd> xa = statesAlongGait(gait.gait, 0), xb = statesAlongGait(gait.gait, 1);
  const std::vector<AffineTerms> ref_a = evaluateAll(*model, xa), ref_b = evaluateAll(*model, xb);
  // The states exercise every row: the terms are finite and differ from state to state.
  for (const AffineTerms& t : ref_a) t.validate(d);
  EXPECT_NE(ref_a.front().h, ref_a.back().h);
  EXPECT_NE(ref_a.front().bcu, ref_a.back().bcu);
  EXPECT_NE(ref_a.front().y, ref_b.front().y);

  std::vector<AffineTerms> par_a, par_b;
  std::latch start(2);
  auto run = [&](const std::vector<Eigen::VectorXd>& xs, std::vector<AffineTerms>& out) {
    const auto data = model->createData();
    out.assign(xs.size(), AffineTerms(d));
    start.arrive_and_wait();
    for (int pass = 0; pass < 2; ++pass)  // twice: the second pass overwrites the first with the same values
      for (std::size_t k = 0; k < xs.size(); ++k) model->evaluate(*data, xs[k], out[k]);
  };
  std::thread ta(run, std::cref(xa), std::ref(par_a)), tb(run, std::cref(xb), std::ref(par_b));
  ta.join();
  tb.join();
  EXPECT_EQ(mismatches(ref_a, par_a), 0);
  EXPECT_EQ(mismatches(ref_b, par_b), 0);
  // A data object of this model that saw other states first gives the same terms too (nothing carries over).
  const auto data = model->createData();
  AffineTerms t(d);
  model->evaluate(*data, xb[7], t);
  model->evaluate(*data, xa[1234], t);
  EXPECT_EQ(mismatches({ref_a[1234]}, {t}), 0);
}

TEST(ControlModelThreads, DataOfAnotherModelOrBeforeAddBarrierIsRejected) {
  const Rabbit rabbit = Rabbit::load(defaultModelPath());
  const GaitFile gait = loadGait(defaultGaitPath());
  RabbitControlModel a(rabbit, gait.gait), b(rabbit, gait.gait);
  const auto data_b = b.createData();
  const Eigen::VectorXd x = surfaceState(gait.gait, gait.gait.phase.theta_plus + 0.1, 1.0);
  AffineTerms t(a.dimensions());
  EXPECT_THROW(a.evaluate(*data_b, x, t), std::invalid_argument);
  rcbf::control::ControllerSettings cs;
  a.applyTorqueBounds(cs);
  rcbf::control::Controller c(a.dimensions(), cs);
  EXPECT_THROW(c.compute(a, *data_b, x), std::invalid_argument);
  const auto data_a = a.createData();
  EXPECT_NO_THROW(c.compute(a, *data_a, x));
  // A barrier added after createData(): the old data has no data for it.
  a.addBarrier(std::make_shared<const FootstepStanceBarrier>(FootstepBarrierShape{}, 10.0, kNominalStone));
  AffineTerms tb(a.dimensions());
  EXPECT_THROW(a.evaluate(*data_a, x, tb), std::invalid_argument);
  EXPECT_NO_THROW(a.evaluate(*a.createData(), x, tb));
  // A footstep barrier's own evaluate rejects another barrier's data.
  const FootstepStanceBarrier f1(FootstepBarrierShape{}, 10.0, kNominalStone), f2(FootstepBarrierShape{}, 10.0, kNominalStone);
  const auto d2 = f2.createData();
  Eigen::VectorXd h(3), Lfh(3);
  Eigen::MatrixXd Lgh(3, 4);
  RabbitControlData rd(a);
  EXPECT_THROW(f1.evaluate(*d2, rd.ctx, h, Lfh, Lgh), std::invalid_argument);
}

}  // namespace
