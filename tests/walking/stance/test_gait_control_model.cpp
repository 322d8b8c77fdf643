// RabbitControlModel: the terms it hands the controllers equal the gait layer's own (eq. 2, eq. 12), and a
// plugged-in barrier sees a context whose Lie derivatives match finite differences along the flow.
#include "../../common/data_root.hpp"
#include "rcbf/control/controller.hpp"
#include "rcbf/walking/gait/zero_dynamics.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace {

using namespace rcbf::walking;

// h = vertical velocity of the swing foot (relative degree one): h' = Lfh + Lgh u from the context.
class SwingVelocityBarrier final : public StanceBarrier {
 public:
  int count() const override { return 1; }
  std::string name(int) const override { return "swing_vz"; }
  void evaluate(StanceBarrierData&, const StanceContext& c, Eigen::Ref<Eigen::VectorXd> h,
                Eigen::Ref<Eigen::VectorXd> Lfh, Eigen::Ref<Eigen::MatrixXd> Lgh) const override {
    h(0) = c.swing.r_dot(1);
    Lfh(0) = (c.swing.Jdot_dq - c.swing.J * c.swing.Dinv_H)(1);
    Lgh.row(0) = (c.swing.J * c.swing.Dinv_B).row(1);
  }
};

TEST(GaitControlModel, TermsMatchTheGaitLayerAndBarrierContextMatchesFiniteDifferences) {
  const Rabbit rabbit = Rabbit::load(rcbf::walking::defaultModelPath());
  const GaitFile gait = loadGait(defaultGaitPath());
  RabbitWorkspace ws(rabbit);
  RabbitControlModel model(rabbit, gait.gait);
  model.addBarrier(std::make_shared<SwingVelocityBarrier>());
  const rcbf::control::Dimensions d = model.dimensions();
  EXPECT_EQ(d.n_state, 10);
  EXPECT_EQ(d.n_outputs, 4);
  EXPECT_EQ(d.n_barriers, 1);
  EXPECT_EQ(d.n_constraints, 3);
  EXPECT_EQ(model.barrierNames(), std::vector<std::string>{"swing_vz"});
  rcbf::control::AffineTerms terms(d);
  Vec10 x = surfaceState(gait.gait, 0.1, 1.2);
  x(kQ32) += 0.03;
  x(5 + kQ42) -= 0.2;
  const auto data = model.createData();
  model.evaluate(*data, Eigen::VectorXd(x), terms);
  terms.validate(d);

  pinnedDynamics(rabbit, ws, x.head<5>(), x.tail<5>());
  OutputTerms o;
  outputDynamics(gait.gait, x.head<5>(), x.tail<5>(), ws.D, ws.H, o);
  EXPECT_LT((terms.y - o.y).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((terms.Lf2y - o.Lf2y).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((terms.LgLfy - o.LgLfy).cwiseAbs().maxCoeff(), 1e-12);
  const ContactRows rows = contactRows(groundReaction(rabbit, ws, x), contactLimits(rabbit));
  EXPECT_LT((terms.Acu - rows.A).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((terms.bcu - rows.b).cwiseAbs().maxCoeff(), 1e-9);

  const Vec4 u(10.0, -20.0, 5.0, 30.0);
  const Vec5 ddq = acceleration(rabbit, ws, x, u);
  const double h = 1e-6;
  Vec10 xp = x, xm = x;
  xp << x.head<5>() + h * x.tail<5>(), x.tail<5>() + h * ddq;
  xm << x.head<5>() - h * x.tail<5>(), x.tail<5>() - h * ddq;
  const double hdot = (swingFoot(rabbit, ws, xp).v(1) - swingFoot(rabbit, ws, xm).v(1)) / (2 * h);
  EXPECT_NEAR(terms.h(0), swingFoot(rabbit, ws, x).v(1), 1e-14);
  EXPECT_NEAR(terms.Lfh(0) + (terms.Lgh.row(0) * u)(0), hdot, 1e-6);

  rcbf::control::ControllerSettings cs;
  model.applyTorqueBounds(cs);
  EXPECT_EQ(cs.u_max, Eigen::VectorXd::Constant(4, 150.0));
  EXPECT_EQ(cs.u_min, Eigen::VectorXd::Constant(4, -150.0));
  EXPECT_THROW(model.addBarrier(nullptr), std::invalid_argument);
}

}  // namespace
