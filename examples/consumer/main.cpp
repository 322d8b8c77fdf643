// The installed rcbf as a dependency: a small QP with rcbf::qp, then one CBF-CLF-QP step with rcbf::control on a
// double integrator y'' = u kept behind a wall. Prints the numbers; exits 1 when one of them is wrong.
#include "rcbf/control/barrier.hpp"
#include "rcbf/control/controller.hpp"
#include "rcbf/control/system.hpp"
#include "rcbf/qp/solver.hpp"

#include <cmath>
#include <cstdio>

namespace {

// x = [p, v], y = p - 1 (target p = 1), y'' = u; safe set p <= 0.5 as the position barrier of eq. (20).
class DoubleIntegrator final : public rcbf::control::AffineSystem {
 public:
  rcbf::control::Dimensions dimensions() const override { return {2, 1, 1, 1, 0}; }
  void evaluate(rcbf::control::SystemData&, const Eigen::VectorXd& x,
                rcbf::control::AffineTerms& out) const override {
    out.y << x(0) - 1.0;
    out.dy << x(1);
    out.Lf2y << 0.0;
    out.LgLfy << 1.0;
    rcbf::control::setPositionBarrier(2.0, 0.5 - x(0), -x(1), 0.0, Eigen::RowVectorXd::Constant(1, -1.0), 0, out.h,
                                      out.Lfh, out.Lgh);
  }
};

}  // namespace

int main() {
  // min 1/2 x'x - [1 1]'x  s.t.  x1 + x2 <= 1: x = (0.5, 0.5).
  rcbf::qp::Problem p;
  p.H = Eigen::Matrix2d::Identity();
  p.g = Eigen::Vector2d(-1.0, -1.0);
  p.A.resize(0, 2);
  p.b.resize(0);
  p.C = Eigen::RowVector2d(1.0, 1.0);
  p.l = Eigen::VectorXd::Constant(1, -rcbf::qp::kInf);
  p.u = Eigen::VectorXd::Constant(1, 1.0);
  const rcbf::qp::Result r = rcbf::qp::solve(p);
  std::printf("qp: %s x = (%.12g, %.12g)\n", rcbf::qp::toString(r.status), r.x(0), r.x(1));
  const bool qp_ok = r.status == rcbf::qp::Status::Solved && std::abs(r.x(0) - 0.5) < 1e-12 &&
                     std::abs(r.x(1) - 0.5) < 1e-12;

  // One control step at p = 0.4, v = 0.1: the CLF pulls towards p = 1; the barrier h = 2 (0.5 - p) - v = 0.1 with
  // the exponential row h' = -2 v - u >= -h allows only u <= -0.1.
  const DoubleIntegrator system;
  rcbf::control::ControllerSettings s;
  s.barriers = {rcbf::control::BarrierSettings{rcbf::control::BarrierKind::Exponential, 1.0, 1e-9}};
  s.u_min = Eigen::VectorXd::Constant(1, -20.0);
  s.u_max = Eigen::VectorXd::Constant(1, 20.0);
  rcbf::control::Controller controller(system.dimensions(), s);
  const auto data = system.createData();
  const rcbf::control::ControlResult& c = controller.compute(system, *data, Eigen::Vector2d(0.4, 0.1));
  std::printf("control: %s u = %.12g, barrier h = %.12g, margin %.3g\n", rcbf::qp::toString(c.status), c.u(0),
              c.barrier_h(0), c.barrier_margin(0));
  // The barrier holds (margin >= 0) and brakes although the target lies ahead.
  const bool control_ok = c.status == rcbf::qp::Status::Solved && c.barrier_margin(0) >= -1e-9 && c.u(0) <= -0.1 + 1e-9;
  return qp_ok && control_ok ? 0 : 1;
}
