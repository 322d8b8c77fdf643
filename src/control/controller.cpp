#include "rcbf/control/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::control {

// Layout of the main QP (z = decision vector, rows of C, equalities A):
//   z = [mu (m) | d (nd) | mu_b (nb, VIOL) | mu_c (k, VIOL)]
//   C = [CLF rows (nd) | barrier rows (nb * rp) | constraint rows (k * rp) | input rows (m, if bounded)]
//   A = [barrier VIOL rows (nb) | constraint VIOL rows (k)]      (VIOL only)
// rp = 2 rows a barrier / constraint in Mode::Robust (eqs. 57-58), 1 otherwise.
// The fallback QP appends s (nb + k, s >= 0) and subtracts s_j from the row(s) of barrier / constraint j.
struct Controller::Impl {
  Dimensions dims;
  ControllerSettings set;
  UncertaintyBounds bounds;
  ResClf clf;
  std::vector<BarrierSettings> bset;
  bool robust_clf = false, robust_rows = false, viol = true, has_input_bounds = false;
  int m = 0, nb = 0, k = 0, nd = 1, rp = 1, nv = 0, ib = 0, ic = 0, neq = 0, nrow = 0;
  int r_bar = 0, r_con = 0, r_in = 0, ns = 0;

  IoLinearization io;
  AffineTerms scratch_terms;
  ClfTerms ct;
  Eigen::VectorXd eta;
  Eigen::MatrixXd LgB, Ab, Ac;                 // nb x m, nb x m, k x m
  Eigen::VectorXd bb, kappa, scale, bc;        // VIOL offsets (44), kappa = gamma / B, dB/dh
  Eigen::VectorXd d1b, d2b, d1c, d2c;          // bounds at this state (B' units for barriers)
  Eigen::VectorXd u_clamped;

  qp::Problem prob, fb;
  qp::Solver solver, fb_solver;
  ControlResult res;

  Impl(const Dimensions& d, const ControllerSettings& s, const UncertaintyBounds& b) : dims(d), set(s) {
    set.validate(dims);
    m = dims.n_outputs;
    nb = dims.n_barriers;
    k = dims.n_constraints;
    setBounds(b);
    clf = makeResClf(m, set.eps, set.Q);
    bset = set.barriers.empty() ? std::vector<BarrierSettings>(nb) : set.barriers;
    robust_clf = set.mode != Mode::Nominal;
    robust_rows = set.mode == Mode::Robust;
    viol = set.viol;
    has_input_bounds = set.u_min.size() == m;
    nd = robust_clf ? 2 : 1;
    rp = robust_rows ? 2 : 1;
    ib = m + nd;
    ic = ib + (viol ? nb : 0);
    nv = ic + (viol ? k : 0);
    neq = viol ? nb + k : 0;
    r_bar = nd;
    r_con = r_bar + nb * rp;
    r_in = r_con + k * rp;
    nrow = r_in + (has_input_bounds ? m : 0);
    ns = nb + k;

    io = IoLinearization(m);
    scratch_terms.resize(dims);
    ct.LgV.setZero(m);
    eta.setZero(2 * m);
    LgB.setZero(nb, m);
    Ab.setZero(nb, m);
    Ac.setZero(k, m);
    bb.setZero(nb);
    kappa.setZero(nb);
    scale.setZero(nb);
    bc.setZero(k);
    d1b.setZero(nb);
    d2b.setZero(nb);
    d1c.setZero(k);
    d2c.setZero(k);
    u_clamped.setZero(m);
    LgLfy.setZero(m, m);
    tmp_m.setZero(m);

    prob.H.setZero(nv, nv);
    prob.g.setZero(nv);
    prob.A.setZero(neq, nv);
    prob.b.setZero(neq);
    prob.C.setZero(nrow, nv);
    prob.l.setConstant(nrow, -qp::kInf);
    prob.u.setConstant(nrow, qp::kInf);
    solver.setup(nv, neq, nrow, false);

    const int nf = nv + ns;
    fb.H.setZero(nf, nf);
    fb.g.setZero(nf);
    fb.A.setZero(neq, nf);
    fb.b.setZero(neq);
    fb.C.setZero(nrow, nf);
    fb.l.setConstant(nrow, -qp::kInf);
    fb.u.setConstant(nrow, qp::kInf);
    fb.lb.setConstant(nf, -qp::kInf);
    fb.ub.setConstant(nf, qp::kInf);
    fb.lb.tail(ns).setZero();
    fb.H.bottomRightCorner(ns, ns).diagonal().setConstant(2.0 * set.fallback_weight);
    for (int j = 0; j < nb; ++j)
      for (int r = 0; r < rp; ++r) fb.C(r_bar + j * rp + r, nv + j) = -1.0;
    for (int i = 0; i < k; ++i)
      for (int r = 0; r < rp; ++r) fb.C(r_con + i * rp + r, nv + nb + i) = -1.0;
    fb_solver.setup(nf, neq, nrow, true);

    res.u.setZero(m);
    res.mu.setZero(m);
    res.u_star.setZero(m);
    res.d.setZero(nd);
    res.mu_b.setZero(nb);
    res.mu_c.setZero(k);
    res.fallback_slack.setZero(ns);
    res.barrier_h.setZero(nb);
    res.barrier_B.setZero(nb);
    res.barrier_margin.setZero(nb);
    res.barrier_exponential_fallback.setZero(nb);
    res.constraint_value.setZero(k);
    res.constraint_margin.setZero(k);
    res.input_margin.setConstant(m, qp::kInf);
  }

  void setBounds(const UncertaintyBounds& b) {
    UncertaintyBounds full = b;
    // A default-constructed bound (empty vectors) means "no uncertainty".
    if (full.barrier_delta1.size() == 0 && full.barrier_delta2.size() == 0) {
      full.barrier_delta1.setZero(dims.n_barriers);
      full.barrier_delta2.setZero(dims.n_barriers);
    }
    if (full.constraint_delta1.size() == 0 && full.constraint_delta2.size() == 0) {
      full.constraint_delta1.setZero(dims.n_constraints);
      full.constraint_delta2.setZero(dims.n_constraints);
    }
    full.validate(dims);
    bounds = full;
  }

  // Per-state terms: I/O linearisation (3-4), CLF (9-11, 41), barrier VIOL data (43-44), constraint data (14).
  void evaluateTerms(const AffineTerms& t) {
    io.compute(t.LgLfy, t.Lf2y, set.min_rcond);
    eta.head(m) = t.y;
    eta.tail(m) = t.dy;
    evaluateClf(clf, eta, robust_clf ? bounds.delta_H_max : 0.0, ct);
    for (int j = 0; j < nb; ++j) {
      const BarrierRow row = barrierRow(bset[j], t.h(j), t.Lfh(j), t.Lgh.row(j), LgB.row(j));
      Ab.row(j).noalias() = LgB.row(j) * io.LgLfy_inv;      // A_b = L_gB (L_gL_fy)^-1, eq. (44)
      bb(j) = row.LfB + LgB.row(j).dot(io.u_star);          // b_b = L_fB + L_gB u*, eq. (44)
      kappa(j) = row.kappa;                                 // gamma / B, eqs. (17, 45)
      scale(j) = row.scale;
      res.barrier_h(j) = t.h(j);
      res.barrier_B(j) = row.B;
      res.barrier_exponential_fallback(j) = row.used_exponential_fallback ? 1 : 0;
      d1b(j) = robust_rows ? std::abs(row.scale) * bounds.barrier_delta1(j) : 0.0;  // h'-bound -> B'-bound
      d2b(j) = robust_rows ? bounds.barrier_delta2(j) : 0.0;
    }
    if (k > 0) {
      Ac.noalias() = t.Acu * io.LgLfy_inv;   // psi_1^c = A_c^u (L_gL_fy)^-1, eqs. (14, 30)
      bc.noalias() = t.Acu * io.u_star;      // psi_0^c = A_c^u u* - b_c^u
      bc -= t.bcu;
    }
    for (int i = 0; i < k; ++i) {
      d1c(i) = robust_rows ? bounds.constraint_delta1(i) : 0.0;
      d2c(i) = robust_rows ? bounds.constraint_delta2(i) : 0.0;
    }
  }

  // One VIOL row  (1 + sgn D2) nu <= rhs - D1  on  nu = a mu + b  (eqs. 46, 57-58; 14 for constraints).
  void setRateRows(int r0, int var, const ConstRowRef& a, double b, double rhs, double d1,
                   double d2) {
    for (int r = 0; r < rp; ++r) {
      const double gain = r == 0 ? 1.0 + d2 : 1.0 - d2;
      auto row = prob.C.row(r0 + r);
      if (viol) {
        row(var) = gain;  // psi_1 mu_b, the mu_b column
        prob.u(r0 + r) = rhs - d1;
      } else {
        row.head(m) = gain * a;  // substituted: gain (a mu + b)
        prob.u(r0 + r) = rhs - d1 - gain * b;
      }
      // With D2 = 0 the second robust row equals the first: keep it inactive.
      if (r == 1 && d2 == 0.0) prob.u(r0 + r) = qp::kInf;
    }
  }

  void buildMainQp() {
    // Cost mu'mu + p d^2 (13, 18, 48) or mu'mu + p1 d1^2 + p2 d2^2 (42, 59), as 1/2 z'Hz.
    prob.H.setZero();
    prob.g.setZero();
    prob.H.diagonal().head(m).setConstant(2.0);
    if (robust_clf) {
      prob.H(m, m) = 2.0 * set.p1;
      prob.H(m + 1, m + 1) = 2.0 * set.p2;
    } else {
      prob.H(m, m) = 2.0 * set.p;
    }
    // CLF rows: psi0 + psi1 mu <= d  (13),  or  psi0_max + (1 +- dG) LgV mu <= d_1,2  (40-41).
    for (int r = 0; r < nd; ++r) {
      const double gain = robust_clf ? (r == 0 ? 1.0 + bounds.delta_G_max : 1.0 - bounds.delta_G_max) : 1.0;
      prob.C.row(r).head(m) = gain * ct.LgV;
      prob.C(r, m + r) = -1.0;
      prob.u(r) = -(robust_clf ? ct.psi0_max : ct.psi0);
    }
    // Barriers (46, 48 nominal; 57-58 robust) and VIOL equalities A_b mu - mu_b = -b_b (43).
    for (int j = 0; j < nb; ++j) {
      setRateRows(r_bar + j * rp, ib + j, Ab.row(j), bb(j), kappa(j), d1b(j), d2b(j));
      if (viol) {
        prob.A.row(j).head(m) = Ab.row(j);
        prob.A(j, ib + j) = -1.0;
        prob.b(j) = -bb(j);
        addViolAugmentation(Ab.row(j), bb(j), ib + j);
      }
    }
    // Model-dependent constraints: mu_c = A_c mu + b_c <= 0 (14), robust rows as for barriers.
    for (int i = 0; i < k; ++i) {
      setRateRows(r_con + i * rp, ic + i, Ac.row(i), bc(i), 0.0, d1c(i), d2c(i));
      if (viol) {
        prob.A.row(nb + i).head(m) = Ac.row(i);
        prob.A(nb + i, ic + i) = -1.0;
        prob.b(nb + i) = -bc(i);
        addViolAugmentation(Ac.row(i), bc(i), ic + i);
      }
    }
    // Model-free input bounds (Remark 2), hard: u_min - u* <= (L_gL_fy)^-1 mu <= u_max - u*.
    if (has_input_bounds) {
      prob.C.block(r_in, 0, m, m) = io.LgLfy_inv;
      prob.l.segment(r_in, m) = set.u_min - io.u_star;
      prob.u.segment(r_in, m) = set.u_max - io.u_star;
    }
  }

  // Adds w (nu - a mu - b)^2 to the cost. It vanishes on the VIOL equality (43), so the solution is that of
  // (48)/(59); it only makes the Hessian positive definite in the mu_b / mu_c directions.
  void addViolAugmentation(const ConstRowRef& a, double b, int var) {
    const double w = 1.0 / (1.0 + a.squaredNorm());
    prob.H.topLeftCorner(m, m).noalias() += (2.0 * w) * a.transpose() * a;
    prob.H.col(var).head(m) -= (2.0 * w) * a.transpose();
    prob.H.row(var).head(m) -= (2.0 * w) * a;
    prob.H(var, var) += 2.0 * w;
    prob.g.head(m) += (2.0 * w * b) * a.transpose();
    prob.g(var) -= 2.0 * w * b;
  }

  bool usable(const qp::Result& r, int n) const {
    return r.status == qp::Status::Solved && r.x.size() == n && r.x.allFinite();
  }

  void solveAll() {
    const qp::Result& r = solver.solve(prob, set.qp);
    res.status = r.status;
    res.qp_iterations = r.iterations;
    res.fallback_slack.setZero();
    if (usable(r, nv)) {
      res.fallback = Fallback::None;
      res.mu = r.x.head(m);
      res.d = r.x.segment(m, nd);
      return;
    }
    // Fallback 1: every barrier / constraint row relaxed by s >= 0 (weight W), input bounds kept hard.
    fb.H.topLeftCorner(nv, nv) = prob.H;
    fb.g.head(nv) = prob.g;
    if (neq > 0) {
      fb.A.leftCols(nv) = prob.A;
      fb.b = prob.b;
    }
    fb.C.leftCols(nv) = prob.C;
    fb.l = prob.l;
    fb.u = prob.u;
    fb.u.head(nd).setConstant(qp::kInf);  // safety first: the CLF rows are dropped (d = 0 by the cost)
    const qp::Result& f = fb_solver.solve(fb, set.qp);
    if (usable(f, nv + ns)) {
      res.fallback = Fallback::SlackQp;
      res.mu = f.x.head(m);
      res.d = f.x.segment(m, nd);
      res.fallback_slack = f.x.tail(ns);
      return;
    }
    // Fallback 2: saturate u* to the input bounds.
    res.fallback = Fallback::Saturation;
    res.d.setZero();
    u_clamped = io.u_star;
    if (has_input_bounds) u_clamped = u_clamped.cwiseMax(set.u_min).cwiseMin(set.u_max);
    tmp_m = u_clamped - io.u_star;
    res.mu.noalias() = LgLfy * tmp_m;  // mu = L_gL_fy (u - u*), the inverse of eq. (3)
  }

  Eigen::MatrixXd LgLfy;  // the decoupling matrix of this step
  Eigen::VectorXd tmp_m;

  void finish(const AffineTerms& t) {
    res.u_star = io.u_star;
    io.input(res.mu, res.u);
    if (has_input_bounds) {
      u_clamped = res.u.cwiseMax(set.u_min).cwiseMin(set.u_max);
      if (u_clamped != res.u) {  // solver tolerance (or saturation): keep u within bounds, mu consistent
        res.u = u_clamped;
        tmp_m = res.u - io.u_star;
        res.mu.noalias() = t.LgLfy * tmp_m;
      }
    }
    // Margins from the applied mu (>= 0: the row holds; worst case over the bounds in the robust modes).
    const double psi0 = robust_clf ? ct.psi0_max : ct.psi0;
    const double lgv_mu = ct.LgV.dot(res.mu);
    res.V = ct.V;
    if (robust_clf) {
      res.clf_margin = std::min(-(psi0 + (1.0 + bounds.delta_G_max) * lgv_mu), -(psi0 + (1.0 - bounds.delta_G_max) * lgv_mu));
    } else {
      res.clf_margin = -(psi0 + lgv_mu);
    }
    auto worst = [](double nu, double rhs, double d1, double d2) {
      return std::min(rhs - d1 - (1.0 + d2) * nu, rhs - d1 - (1.0 - d2) * nu);
    };
    for (int j = 0; j < nb; ++j) {
      res.mu_b(j) = Ab.row(j).dot(res.mu) + bb(j);
      res.barrier_margin(j) = worst(res.mu_b(j), kappa(j), d1b(j), d2b(j));
    }
    for (int i = 0; i < k; ++i) {
      res.mu_c(i) = Ac.row(i).dot(res.mu) + bc(i);
      res.constraint_value(i) = res.mu_c(i);
      res.constraint_margin(i) = worst(res.mu_c(i), 0.0, d1c(i), d2c(i));
    }
    if (has_input_bounds)
      for (int i = 0; i < m; ++i) res.input_margin(i) = std::min(res.u(i) - set.u_min(i), set.u_max(i) - res.u(i));
  }

  const ControlResult& compute(const AffineTerms& t) {
    if (set.timing) return computeTimed(t);
    t.validate(dims);
    LgLfy = t.LgLfy;
    evaluateTerms(t);
    buildMainQp();
    solveAll();
    finish(t);
    return res;
  }

  // compute() with a clock read between its phases (ControlTiming).
  const ControlResult& computeTimed(const AffineTerms& t) {
    using Clock = std::chrono::steady_clock;
    const auto seconds = [](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double>(b - a).count();
    };
    const auto t0 = Clock::now();
    t.validate(dims);
    const auto t1 = Clock::now();
    LgLfy = t.LgLfy;
    evaluateTerms(t);
    const auto t2 = Clock::now();
    buildMainQp();
    const auto t3 = Clock::now();
    solveAll();
    const auto t4 = Clock::now();
    finish(t);
    const auto t5 = Clock::now();
    res.timing = {seconds(t0, t1), seconds(t1, t2), seconds(t2, t3), seconds(t3, t4), seconds(t4, t5)};
    return res;
  }
};

Controller::Controller(const Dimensions& dims, const ControllerSettings& settings, const UncertaintyBounds& bounds)
    : impl_(std::make_unique<Impl>(dims, settings, bounds)) {}
Controller::~Controller() = default;
Controller::Controller(Controller&&) noexcept = default;
Controller& Controller::operator=(Controller&&) noexcept = default;

const ControlResult& Controller::compute(const AffineTerms& nominal_terms) { return impl_->compute(nominal_terms); }

const ControlResult& Controller::compute(const AffineSystem& nominal, SystemData& data, const Eigen::VectorXd& x) {
  const Dimensions& d = impl_->dims;
  if (x.size() != d.n_state)
    throw std::invalid_argument("Controller::compute: state has " + std::to_string(x.size()) + " entries, expected n_state = " +
                                std::to_string(d.n_state));
  if (!x.allFinite()) throw std::invalid_argument("Controller::compute: state x is not finite");
  if (!data.createdBy(nominal))
    throw std::invalid_argument("Controller::compute: data was not created by this system (use nominal.createData())");
  nominal.evaluate(data, x, impl_->scratch_terms);
  return impl_->compute(impl_->scratch_terms);
}

void Controller::setBounds(const UncertaintyBounds& bounds) { impl_->setBounds(bounds); }
const UncertaintyBounds& Controller::bounds() const { return impl_->bounds; }
const ControllerSettings& Controller::settings() const { return impl_->set; }
const Dimensions& Controller::dimensions() const { return impl_->dims; }
const ResClf& Controller::clf() const { return impl_->clf; }
const ControlResult& Controller::result() const { return impl_->res; }
const qp::Problem& Controller::lastProblem() const { return impl_->prob; }

}  // namespace rcbf::control
