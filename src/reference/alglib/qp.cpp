#include "rcbf/reference/alglib/qp.hpp"

#include "rcbf/qp/validate.hpp"

#include <optimization.h>

#include <algorithm>
#include <cmath>

namespace rcbf::reference {
namespace {

// Residuals and objective of `r` from the raw data (same definitions as the rcbf solver).
void fillResiduals(const qp::Problem& P, qp::Result& r) {
  const Eigen::VectorXd hx = P.H * r.x;
  r.objective = r.x.dot(0.5 * hx + P.g);
  Eigen::VectorXd st = hx + P.g + r.w;
  if (P.p() > 0) st += P.A.transpose() * r.y;
  if (P.m() > 0) st += P.C.transpose() * r.z;
  r.dual_residual = st.size() ? st.cwiseAbs().maxCoeff() : 0.0;
  double viol = 0.0;
  if (P.p() > 0) viol = (P.A * r.x - P.b).cwiseAbs().maxCoeff();
  if (P.m() > 0) {
    const Eigen::VectorXd cx = P.C * r.x;
    viol = std::max({viol, (P.l - cx).maxCoeff(), (cx - P.u).maxCoeff()});
  }
  if (P.lb.size()) viol = std::max(viol, (P.lb - r.x).maxCoeff());
  if (P.ub.size()) viol = std::max(viol, (r.x - P.ub).maxCoeff());
  r.primal_residual = std::max(viol, 0.0);
}

}  // namespace

qp::Result solveAlglib(const qp::Problem& P, const AlglibSettings& settings) {
  qp::Result res;
  if (const char* msg = qp::validate(P)) {
    res.status = qp::Status::InvalidInput;
    res.message = msg;
    return res;
  }
  const int n = P.n(), p = P.p(), m = P.m();
  try {
    alglib::minqpstate state;
    alglib::minqpcreate(n, state);
    alglib::real_2d_array H;
    H.setlength(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) H(i, j) = P.H(i, j);
    alglib::minqpsetquadraticterm(state, H, false);
    alglib::real_1d_array g;
    g.setcontent(n, P.g.data());
    alglib::minqpsetlinearterm(state, g);
    if (P.lb.size() || P.ub.size()) {
      alglib::real_1d_array bl, bu;
      bl.setlength(n);
      bu.setlength(n);
      for (int j = 0; j < n; ++j) {
        bl[j] = P.lb.size() ? P.lb[j] : alglib::fp_neginf;
        bu[j] = P.ub.size() ? P.ub[j] : alglib::fp_posinf;
      }
      alglib::minqpsetbc(state, bl, bu);
    }
    const int k = p + m;
    if (k > 0) {
      alglib::real_2d_array C;
      alglib::real_1d_array al, au;
      C.setlength(k, n);
      al.setlength(k);
      au.setlength(k);
      for (int i = 0; i < p; ++i) {
        for (int j = 0; j < n; ++j) C(i, j) = P.A(i, j);
        al[i] = au[i] = P.b[i];
      }
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j < n; ++j) C(p + i, j) = P.C(i, j);
        al[p + i] = std::isinf(P.l[i]) ? alglib::fp_neginf : P.l[i];
        au[p + i] = std::isinf(P.u[i]) ? alglib::fp_posinf : P.u[i];
      }
      alglib::minqpsetlc2dense(state, C, al, au, k);
    }
    alglib::real_1d_array s;
    s.setlength(n);
    for (int j = 0; j < n; ++j) s[j] = 1.0;
    if (settings.autoscale) alglib::minqpsetscaleautodiag(state);
    else alglib::minqpsetscale(state, s);
    if (settings.method == AlglibMethod::Bleic)
      alglib::minqpsetalgobleic(state, 0.0, 0.0, settings.eps, settings.max_iterations);
    else
      alglib::minqpsetalgodenseipm(state, settings.eps);
    alglib::minqpoptimize(state);
    alglib::real_1d_array x;
    alglib::minqpreport rep;
    alglib::minqpresults(state, x, rep);
    res.x.resize(n);
    for (int j = 0; j < n; ++j) res.x[j] = x[j];
    res.y.setZero(p);
    res.z.setZero(m);
    res.w.setZero(n);
    if (rep.laglc.length() == k)
      for (int i = 0; i < k; ++i) (i < p ? res.y[i] : res.z[i - p]) = rep.laglc[i];
    if (rep.lagbc.length() == n && (P.lb.size() || P.ub.size()))
      for (int j = 0; j < n; ++j) res.w[j] = rep.lagbc[j];
    res.iterations = static_cast<int>(rep.inneriterationscount);
    const int code = static_cast<int>(rep.terminationtype);
    if (code == 5) res.status = qp::Status::MaxIterations;
    else if (code > 0) res.status = qp::Status::Solved;
    else if (code == -3 || code == -2) res.status = qp::Status::PrimalInfeasible;
    else if (code == -4 || code == -9) res.status = qp::Status::NonConvex;
    else res.status = qp::Status::InvalidInput;
    fillResiduals(P, res);
  } catch (const alglib::ap_error& e) {
    res.status = qp::Status::InvalidInput;
    res.message = "ALGLIB rejected the problem";
  }
  return res;
}

}  // namespace rcbf::reference
