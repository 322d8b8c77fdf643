#include "rcbf/walking/gait/gait_optimizer.hpp"

#include "rcbf/core/input_error.hpp"
#include "rcbf/version.hpp"
#include "rcbf/walking/gait/bezier.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <iomanip>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rcbf::walking {
namespace {

constexpr int kNamed = 7;  // q1-, q41-, q42-, alpha_{M-1}

// Lower / upper bounds of the decision variables (rad, rad/s): the rows of alpha are hips then knees.
void parameterBounds(int degree, std::vector<double>& lo, std::vector<double>& hi) {
  const int n = gaitParameterCount(degree);
  lo.assign(n, 0.0);
  hi.assign(n, 0.0);
  auto row = [&](int i, int r) {
    lo[i] = r < 2 ? -1.5 : 0.0;
    hi[i] = r < 2 ? 1.5 : 1.8;
  };
  lo[0] = -0.4, hi[0] = 0.6;  // torso
  lo[1] = 0.0, hi[1] = 1.2;   // stance knee at impact
  lo[2] = 0.0, hi[2] = 1.2;   // swing knee at impact
  for (int i = kNamed; i < n - 1; ++i) row(i, (i - kNamed) % 4);
  for (int r = 0; r < 4; ++r) row(3 + r, r);
  lo[n - 1] = 0.2, hi[n - 1] = 5.0;  // theta+'
}

// The lowest swing foot height where the foot crosses x = x_edge between two samples (linear between them; the
// samples run from x = -L to L, so it crosses every edge inside); +inf if it does not.
double heightAtCrossing(const std::vector<OrbitSample>& samples, double x_edge) {
  double z = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const Vec2 a = samples[i].swing_foot, b = samples[i + 1].swing_foot;
    if ((a(0) - x_edge) * (b(0) - x_edge) > 0.0 || a(0) == b(0)) continue;
    const double t = (x_edge - a(0)) / (b(0) - a(0));
    z = std::min(z, a(1) + t * (b(1) - a(1)));
  }
  return z;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << std::setprecision(6) << v;
  return s.str();
}

}  // namespace

void GaitOptimizerSettings::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0)) throw rcbf::InputError(std::string("gait optimizer: ") + name + " must be > 0, got " + fmt(v));
  };
  positive(step_length, "step_length");
  if (!std::isfinite(step_height)) throw rcbf::InputError("gait optimizer: step_height must be finite");
  positive(stone_width, "stone_width");
  positive(corner_clearance, "corner_clearance");
  if (speed) positive(*speed, "speed");
  if (reach_R1) positive(*reach_R1, "reach_R1");
  if (!(reach_inset >= 0.0 && reach_inset < 0.5 * stone_width))
    throw rcbf::InputError("gait optimizer: reach_inset must be in [0, stone_width / 2), got " + fmt(reach_inset));
  if (speed_min) positive(*speed_min, "speed_min");
  if (speed_max) positive(*speed_max, "speed_max");
  if (speed_min && speed_max && !(*speed_min < *speed_max))
    throw rcbf::InputError("gait optimizer: speed_min must be < speed_max, got " + fmt(*speed_min) + ", " +
                           fmt(*speed_max));
  if (degree < 4 || degree > kMaxBezierDegree)
    throw rcbf::InputError("gait optimizer: degree must be in 4.." + std::to_string(kMaxBezierDegree) +
                           ", got " + std::to_string(degree));
  positive(torque_limit, "torque_limit");
  if (contact_pull_mass) positive(*contact_pull_mass, "contact_pull_mass");
  if (!(min_normal_fraction >= 0.0)) throw rcbf::InputError("gait optimizer: min_normal_fraction must be >= 0");
  positive(friction, "friction");
  positive(clearance_mid, "clearance_mid");
  if (!(clearance_floor >= 0.0)) throw rcbf::InputError("gait optimizer: clearance_floor must be >= 0");
  positive(descent_rate, "descent_rate");
  if (descent_max && !(*descent_max > descent_rate))
    throw rcbf::InputError("gait optimizer: descent_max must be > descent_rate " + fmt(descent_rate) + ", got " +
                           fmt(*descent_max));
  if (!(max_eigenvalue > 0.0 && max_eigenvalue < 1.0))
    throw rcbf::InputError("gait optimizer: max_eigenvalue must be in (0, 1), got " + fmt(max_eigenvalue));
  positive(min_phase_velocity, "min_phase_velocity");
  ZeroDynamicsSettings{steps, samples}.validate();
  ZeroDynamicsSettings{final_steps, final_samples}.validate();
  if (max_evaluations < 1) throw rcbf::InputError("gait optimizer: max_evaluations must be >= 1");
  positive(max_seconds, "max_seconds");
  positive(tolerance, "tolerance");
  if (initial && initial->size() != gaitParameterCount(degree))
    throw rcbf::InputError("gait optimizer: initial guess must have " + std::to_string(gaitParameterCount(degree)) +
                           " entries for degree " + std::to_string(degree) + ", got " +
                           std::to_string(initial->size()));
}

Vec5 preImpactConfiguration(const Rabbit& rabbit, double L, double q1, double q41, double q42, double dh) {
  const double lf = rabbit.description().femur.length, lt = rabbit.description().tibia.length;
  auto leg = [&](double k) { return std::sqrt(lf * lf + lt * lt + 2.0 * lf * lt * std::cos(k)); };
  const double r1 = leg(q41), r2 = leg(q42);
  double xh = 0.0, zh = 0.0;
  bool reach = L > 0.0;
  if (dh == 0.0) {
    // Hip at the upper intersection of the circles |p| = r1 (stance foot at 0) and |p - (L, 0)| = r2.
    xh = (r1 * r1 - r2 * r2 + L * L) / (2.0 * L);
    const double zh2 = r1 * r1 - xh * xh;
    reach = reach && zh2 > 0.0;
    if (reach) zh = std::sqrt(zh2);
  } else {
    // The same with the swing foot at P = (L, dh): a along P from the stance foot, h across it (upwards); the hip
    // must be above both feet.
    const double d = std::hypot(L, dh);
    const double a = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    const double h2 = r1 * r1 - a * a;
    reach = reach && h2 > 0.0;
    if (reach) {
      const double h = std::sqrt(h2);
      xh = (a * L - h * dh) / d;
      zh = (a * dh + h * L) / d;
      reach = zh > std::max(0.0, dh);
    }
  }
  if (!reach)
    throw std::invalid_argument("pre-impact configuration: legs of lengths " + fmt(r1) + ", " + fmt(r2) +
                                " m cannot span a step of " + fmt(L) + " m" +
                                (dh == 0.0 ? std::string() : " and height " + fmt(dh) + " m"));
  const double theta1 = std::atan2(xh, zh);      // stance foot -> hip
  const double theta2 = std::atan2(xh - L, zh - dh);  // swing foot -> hip
  Vec5 q;
  q(kQ1) = q1;
  q(kQ41) = q41;
  q(kQ42) = q42;
  q(kQ31) = theta1 - kneeOffset(lf, lt, q41).beta - q1;
  q(kQ32) = theta2 - kneeOffset(lf, lt, q42).beta - q1;
  return q;
}

double maxStepSpan(const Rabbit& rabbit) {
  const Description& d = rabbit.description();
  return kMaxStepSpanFraction * 2.0 * (d.femur.length + d.tibia.length);
}

int gaitParameterCount(int degree) { return kNamed + 4 * (degree - 3) + 1; }

Gait gaitFromParameters(const Rabbit& rabbit, RabbitWorkspace& ws, const GaitOptimizerSettings& s,
                        const Eigen::VectorXd& p) {
  const int M = s.degree;
  if (p.size() != gaitParameterCount(M))
    throw std::invalid_argument("gait parameters: expected " + std::to_string(gaitParameterCount(M)) + " entries");
  const Vec5 q_minus = preImpactConfiguration(rabbit, s.step_length, p(0), p(1), p(2), s.step_height);
  Gait g;
  g.alpha.setZero(kNu, M + 1);
  g.alpha.col(M) = q_minus.head<4>();
  g.alpha.col(M - 1) = p.segment<4>(3);
  for (int k = 2; k <= M - 2; ++k) g.alpha.col(k) = p.segment<4>(kNamed + 4 * (k - 2));
  const double theta_minus = q_minus(kQ1) + q_minus(kQ31) +
                             kneeOffset(rabbit.description().femur.length, rabbit.description().tibia.length,
                                        q_minus(kQ41)).beta;
  g.phase = makePhaseVariable(rabbit, theta_minus - 1.0, theta_minus);  // theta+ set by hybrid invariance
  imposeHybridInvariance(rabbit, ws, g);
  return g;
}

Eigen::VectorXd gaitParameters(const Gait& g, double dtheta_plus) {
  const int M = g.degree();
  Eigen::VectorXd p(gaitParameterCount(M));
  p(0) = g.phase.theta_minus - g.alpha(kQ31, M) -
         kneeOffset(g.phase.femur_length, g.phase.tibia_length, g.alpha(kQ41, M)).beta;
  p(1) = g.alpha(kQ41, M);
  p(2) = g.alpha(kQ42, M);
  p.segment<4>(3) = g.alpha.col(M - 1);
  for (int k = 2; k <= M - 2; ++k) p.segment<4>(kNamed + 4 * (k - 2)) = g.alpha.col(k);
  p(p.size() - 1) = dtheta_plus;
  return p;
}

Eigen::VectorXd initialGaitParameters(const Rabbit& rabbit, RabbitWorkspace& ws, const GaitOptimizerSettings& s) {
  // Torso leaning slightly forward, knees slightly bent at impact; the joints move linearly from the
  // relabelled impact configuration to the pre-impact one, the swing knee folds mid-step.
  const int M = s.degree;
  const double q1 = 0.1, q41 = 0.25, q42 = 0.1;
  const Vec5 q_minus = preImpactConfiguration(rabbit, s.step_length, q1, q41, q42, s.step_height);
  const Vec4 a0 = relabel(q_minus).head<4>(), aM = q_minus.head<4>();
  Eigen::VectorXd p(gaitParameterCount(M));
  p(0) = q1, p(1) = q41, p(2) = q42;
  auto lin = [&](int k) { return Vec4(a0 + (aM - a0) * (double(k) / M)); };
  p.segment<4>(3) = lin(M - 1);
  for (int k = 2; k <= M - 2; ++k) {
    Vec4 a = lin(k);
    a(kQ42) += 0.6 * std::sin(M_PI * k / M);
    p.segment<4>(kNamed + 4 * (k - 2)) = a;
  }
  p(p.size() - 1) = 1.0;
  try {
    const Gait g = gaitFromParameters(rabbit, ws, s, p);
    const ZeroDynamics zd = integrateZeroDynamics(rabbit, ws, g, {s.steps, s.samples});
    const double wp = zd.fixedPointWPlus();
    if (wp > 0.0 && zd.eigenvalue() < 1.0) p(p.size() - 1) = std::sqrt(wp);
  } catch (const std::invalid_argument&) {
  }
  return p;
}

GaitEvaluation evaluateGaitParameters(const Rabbit& rabbit, RabbitWorkspace& ws, const GaitOptimizerSettings& s,
                                      const Eigen::VectorXd& p, int steps) {
  GaitEvaluation e;
  const Gait g = gaitFromParameters(rabbit, ws, s, p);
  const ZeroDynamics zd = integrateZeroDynamics(rabbit, ws, g, {steps, s.samples});
  const double dtp = p(p.size() - 1);
  const double w_plus = dtp * dtp;
  const Orbit o = evaluateStep(rabbit, ws, g, zd, w_plus, s.samples);
  const double mg = rabbit.description().totalMass() * rabbit.description().gravity;
  const double dh = s.step_height;
  e.objective = o.properties.torque_cost;
  auto add = [&](std::string name, double v, bool eq = false) { e.rows.push_back({std::move(name), v, eq}); };
  add("periodicity", zd.periodicityDefect(w_plus) / w_plus, true);
  add("eigenvalue", zd.eigenvalue() - s.max_eigenvalue);
  const double vmin2 = s.min_phase_velocity * s.min_phase_velocity;
  const int stride = zd.steps / (s.samples - 1);
  for (int i = 0; i < s.samples; ++i) {
    const int k = i * stride;
    const double w = zd.phi_h[k] * w_plus + zd.phi_p[k];
    const OrbitSample& S = o.samples[i];
    const std::string at = "[s=" + fmt(S.s) + "]";
    add("phase_velocity" + at, (vmin2 - w) / vmin2);
    for (int j = 0; j < kNu; ++j)
      add(std::string("torque_") + kOutputNames[j] + at, std::pow(S.u(j) / s.torque_limit, 2) - 1.0);
    add("normal_force" + at, s.min_normal_fraction - S.lambda(1) / mg);
    add("friction+" + at, (S.lambda(0) - s.friction * S.lambda(1)) / mg);
    add("friction-" + at, (-S.lambda(0) - s.friction * S.lambda(1)) / mg);
    if (s.torso_max)  // the unactuated torso's pitch |q1| <= torso_max (none by default: flat gaits as they were)
      add("torso" + at, std::abs(S.q(4)) / *s.torso_max - 1.0);
    if (s.contact_pull_mass)  // the normal force a soft contact needs against the leg's turning (none by default)
      add("contact_pull" + at,
          (*s.contact_pull_mass * stanceFootPull(rabbit, S.q, S.dq) - S.lambda(1)) / mg);
    if (s.reach_R1) {  // inside O1 of the target's window (footstep_barriers.hpp g1 >= 0)
      const double l_max = s.step_length + 0.5 * s.stone_width - s.reach_inset;
      add("reach" + at, (std::hypot(S.swing_foot(0) + *s.reach_R1, S.swing_foot(1) - dh) - (*s.reach_R1 + l_max)) /
                            s.clearance_mid);
    }
    if (i > 0 && i < s.samples - 1)  // above the line dh (2 s - 1) from the start height -dh to the end height dh
      add("clearance" + at, (s.clearance_floor * 4.0 * S.s * (1.0 - S.s) + dh * (2.0 * S.s - 1.0) - S.swing_foot(1)) /
                                s.clearance_mid);
  }
  if (dh != 0.0) {  // the stone corners that stick up into the foot's path (none at dh = 0)
    const double w2 = 0.5 * s.stone_width, L = s.step_length;
    auto corner = [&](const char* name, double x_edge, double top) {
      add(name, (top + s.corner_clearance - heightAtCrossing(o.samples, x_edge)) / s.clearance_mid);
    };
    if (dh > 0.0) {
      corner("corner_current_back", -w2, 0.0);
      corner("corner_target_near", L - w2, dh);
    } else {
      corner("corner_previous_front", -L + w2, -dh);
      corner("corner_current_front", w2, 0.0);
    }
  }
  add("clearance_mid", (s.clearance_mid - o.properties.min_clearance_mid) / s.clearance_mid);
  const SwingFoot end = swingFoot(rabbit, ws, surfaceState(g, g.phase.theta_minus, 1.0));
  add("swing_descent", (end.v(1) + s.descent_rate) / s.descent_rate);
  if (s.descent_max) add("swing_descent_max", (-*s.descent_max - end.v(1)) / s.descent_rate);
  if (s.touchdown_forward)  // scaled by the descent rate (a forward rate may be 0)
    add("touchdown_forward", (end.v(0) - *s.touchdown_forward) / s.descent_rate);
  const Vec2 I = zd.unit_impact.impulse;
  add("impact_friction+", (I(0) - s.friction * I(1)) / I.norm());
  add("impact_friction-", (-I(0) - s.friction * I(1)) / I.norm());
  add("liftoff", s.min_liftoff - zd.unit_impact.liftoff_velocity);
  if (s.speed) add("speed", (o.properties.speed - *s.speed) / *s.speed, true);
  if (s.speed_min) add("speed_min", (*s.speed_min - o.properties.speed) / *s.speed_min);
  if (s.speed_max) add("speed_max", (o.properties.speed - *s.speed_max) / *s.speed_max);
  return e;
}

GaitOptimizerResult optimizeGait(const Rabbit& rabbit, const GaitOptimizerSettings& s, std::ostream* progress) {
  s.validate();
  if (!(std::hypot(s.step_length, s.step_height) <= maxStepSpan(rabbit)))
    throw rcbf::InputError("gait optimizer: step_length, step_height: expected a step of at most " +
                           fmt(maxStepSpan(rabbit)) + " m (maxStepSpan), got " + fmt(s.step_length) + ", " +
                           fmt(s.step_height));
  RabbitWorkspace ws(rabbit);
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::VectorXd p0 = s.initial ? *s.initial : initialGaitParameters(rabbit, ws, s);
  const int n = static_cast<int>(p0.size());
  GaitEvaluation e0;
  try {
    e0 = evaluateGaitParameters(rabbit, ws, s, p0, s.steps);
  } catch (const std::invalid_argument& e) {
    throw rcbf::InputError("gait optimizer: step_length " + fmt(s.step_length) + " m: the " +
                           (s.initial ? "given" : "built-in") + " initial guess is not a step (" + e.what() +
                           "); expected a shorter step or another initial guess");
  }
  int n_ineq = 0, n_eq = 0;
  for (const auto& r : e0.rows) (r.equality ? n_eq : n_ineq)++;
  const double f_scale = std::max(e0.objective, 1.0);

  // Objective and constraints share one evaluation and one forward-difference Jacobian per point.
  struct Cache {
    std::vector<double> x;
    double f = 0.0;
    std::vector<double> c;
    std::vector<double> grad_f, jac;  // jac row-major (rows x n)
    bool has_grad = false;
  } cache;
  int evaluations = 0;
  double best_violation = std::numeric_limits<double>::infinity(), best_f = 0.0;
  Eigen::VectorXd best_p = p0;
  auto raw = [&](const Eigen::VectorXd& p, double& f, std::vector<double>& c) {
    ++evaluations;
    GaitEvaluation ev;
    bool ok = true;
    try {
      ev = evaluateGaitParameters(rabbit, ws, s, p, s.steps);
      ok = std::isfinite(ev.objective);
      for (const auto& r : ev.rows) ok = ok && std::isfinite(r.value);
    } catch (const std::invalid_argument&) {
      ok = false;
    }
    c.assign(e0.rows.size(), 0.0);
    if (!ok) {  // not a valid step: report every row violated
      f = 10.0;
      std::fill(c.begin(), c.end(), 1.0);
      return;
    }
    f = ev.objective / f_scale;
    double viol = 0.0;
    for (std::size_t i = 0; i < ev.rows.size(); ++i) {
      c[i] = ev.rows[i].value;
      viol = std::max(viol, ev.rows[i].equality ? std::abs(c[i]) : c[i]);
    }
    if (viol <= 10 * s.tolerance ? (best_violation > 10 * s.tolerance || f < best_f) : viol < best_violation) {
      best_violation = viol;
      best_f = f;
      best_p = p;
    }
    if (progress && evaluations % 200 == 0) {
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      *progress << "gait optimize: " << std::setw(6) << evaluations << " evaluations  " << std::fixed
                << std::setprecision(1) << secs << " s  best cost " << std::setprecision(2) << best_f * f_scale
                << " N^2 m s  best max violation " << std::scientific << std::setprecision(2) << best_violation
                << std::defaultfloat << std::setprecision(6) << "\n";
    }
  };
  auto evaluate = [&](const double* x, bool need_grad) {
    std::vector<double> xv(x, x + n);
    if (xv == cache.x && (cache.has_grad || !need_grad)) return;
    Eigen::Map<const Eigen::VectorXd> p(x, n);
    if (xv != cache.x) {
      raw(p, cache.f, cache.c);
      cache.x = xv;
      cache.has_grad = false;
    }
    if (need_grad) {
      const std::size_t m = cache.c.size();
      cache.grad_f.assign(n, 0.0);
      cache.jac.assign(m * n, 0.0);
      Eigen::VectorXd pp = p;
      double f1;
      std::vector<double> c1;
      for (int j = 0; j < n; ++j) {
        const double hstep = 1e-6 * std::max(1.0, std::abs(p(j)));
        pp(j) = p(j) + hstep;
        raw(pp, f1, c1);
        pp(j) = p(j);
        cache.grad_f[j] = (f1 - cache.f) / hstep;
        for (std::size_t i = 0; i < m; ++i) cache.jac[i * n + j] = (c1[i] - cache.c[i]) / hstep;
      }
      cache.has_grad = true;
    }
  };
  // Row indices of the inequality and equality groups.
  std::vector<int> ineq_rows, eq_rows;
  for (std::size_t i = 0; i < e0.rows.size(); ++i) (e0.rows[i].equality ? eq_rows : ineq_rows).push_back(int(i));
  struct Ctx {
    decltype(evaluate)* eval;
    Cache* cache;
    std::vector<int>* rows;
    int n;
  };
  Ctx obj_ctx{&evaluate, &cache, nullptr, n}, ineq_ctx{&evaluate, &cache, &ineq_rows, n},
      eq_ctx{&evaluate, &cache, &eq_rows, n};
  auto objective = [](unsigned, const double* x, double* grad, void* data) -> double {
    auto* c = static_cast<Ctx*>(data);
    (*c->eval)(x, grad != nullptr);
    if (grad) std::copy(c->cache->grad_f.begin(), c->cache->grad_f.end(), grad);
    return c->cache->f;
  };
  auto constraints = [](unsigned m, double* result, unsigned, const double* x, double* grad, void* data) {
    auto* c = static_cast<Ctx*>(data);
    (*c->eval)(x, grad != nullptr);
    for (unsigned i = 0; i < m; ++i) {
      const int r = (*c->rows)[i];
      result[i] = c->cache->c[r];
      if (grad)
        for (int j = 0; j < c->n; ++j) grad[i * c->n + j] = c->cache->jac[r * c->n + j];
    }
  };
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  std::vector<double> lo, hi;
  parameterBounds(s.degree, lo, hi);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(objective, &obj_ctx);
  opt.add_inequality_mconstraint(constraints, &ineq_ctx, std::vector<double>(ineq_rows.size(), s.tolerance));
  if (!eq_rows.empty())
    opt.add_equality_mconstraint(constraints, &eq_ctx, std::vector<double>(eq_rows.size(), s.tolerance));
  opt.set_ftol_rel(s.tolerance);
  opt.set_xtol_rel(1e-8);
  // SLSQP restarted from the best point until a round improves the cost by less than 0.1 % (its quasi-Newton
  // model is rebuilt each round), within the evaluation and time budgets.
  GaitOptimizerResult res;
  double previous = std::numeric_limits<double>::infinity();
  for (int round = 0; round < 8; ++round) {
    std::vector<double> x(best_p.data(), best_p.data() + n);
    for (int j = 0; j < n; ++j) x[j] = std::clamp(x[j], lo[j], hi[j]);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (elapsed >= s.max_seconds || evaluations >= s.max_evaluations) break;
    opt.set_maxtime(s.max_seconds - elapsed);
    opt.set_maxeval(std::max(1, (s.max_evaluations - evaluations) / (n + 1)));
    double fval = 0.0;
    try {
      const nlopt::result r = opt.optimize(x, fval);
      res.status = std::to_string(static_cast<int>(r));
    } catch (const std::exception& ex) {
      res.status = std::string("stopped: ") + ex.what();
    }
    if (progress)
      *progress << "gait optimize: round " << round + 1 << " ends with cost " << best_f * f_scale
                << " N^2 m s, max violation " << best_violation << " (NLopt " << res.status << ")\n";
    if (best_violation <= 10 * s.tolerance && best_f > previous * (1.0 - 1e-3)) break;
    previous = best_violation <= 10 * s.tolerance ? best_f : previous;
  }
  // The best point seen (SLSQP may end on a worse iterate after a failed line search).
  res.parameters = best_p;
  res.gait = gaitFromParameters(rabbit, ws, s, res.parameters);
  const GaitEvaluation fin = evaluateGaitParameters(rabbit, ws, s, res.parameters, s.final_steps);
  res.objective = fin.objective;
  res.max_violation = 0.0;
  // Worst row of each group ("torque_q31[s=0.2]" -> group "torque_q31").
  for (const auto& r : fin.rows) {
    const double v = r.equality ? std::abs(r.value) : r.value;
    res.max_violation = std::max(res.max_violation, std::max(v, 0.0));
    const std::string group = r.name.substr(0, r.name.find('['));
    auto it = std::find_if(res.constraints.begin(), res.constraints.end(),
                           [&](const ConstraintValue& c) { return c.name == group; });
    if (it == res.constraints.end())
      res.constraints.push_back({group, r.value, r.equality});
    else if ((r.equality ? std::abs(r.value) : r.value) > (it->equality ? std::abs(it->value) : it->value))
      it->value = r.value;
  }
  res.orbit = periodicOrbit(rabbit, ws, res.gait, {s.final_steps, s.final_samples});
  res.feasible = res.max_violation <= 10 * s.tolerance && res.orbit.exists;
  res.evaluations = evaluations;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

GaitFile gaitFile(const GaitOptimizerResult& r, const GaitOptimizerSettings& s, const Rabbit& rabbit,
                  const std::string& model_file, const std::string& command) {
  GaitFile f;
  f.gait = r.gait;
  f.properties = r.orbit.properties;
  f.properties.step_height = s.step_height;
  f.model_file = model_file;
  f.load_mass = rabbit.options().load_mass;
  if (f.load_mass > 0.0) f.load_position = rabbit.options().loadPosition(rabbit.description());
  f.rotor_inertia = rabbit.options().rotor_inertia;
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  auto& p = f.provenance;
  p.emplace_back("command", command);
  p.emplace_back("rcbf_version", kVersion);
  p.emplace_back("git", kGitDescribe);
  p.emplace_back("date", date);
  p.emplace_back("method", "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta");
  p.emplace_back("objective_torque_cost", fmt(r.objective));
  p.emplace_back("max_constraint_violation", fmt(r.max_violation));
  p.emplace_back("feasible", r.feasible ? "true" : "false");
  p.emplace_back("evaluations", std::to_string(r.evaluations));
  p.emplace_back("seconds", fmt(r.seconds));
  p.emplace_back("nlopt_status", r.status);
  p.emplace_back("settings.step_length", fmt(s.step_length));
  if (s.step_height != 0.0) {
    p.emplace_back("settings.step_height", fmt(s.step_height));
    p.emplace_back("settings.stone_width", fmt(s.stone_width));
    p.emplace_back("settings.corner_clearance", fmt(s.corner_clearance));
  }
  p.emplace_back("settings.speed", s.speed ? fmt(*s.speed) : "free");
  if (s.reach_R1) p.emplace_back("settings.reach_R1", fmt(*s.reach_R1));
  if (s.speed_min) p.emplace_back("settings.speed_min", fmt(*s.speed_min));
  if (s.speed_max) p.emplace_back("settings.speed_max", fmt(*s.speed_max));
  if (s.contact_pull_mass) p.emplace_back("settings.contact_pull_mass", fmt(*s.contact_pull_mass));
  p.emplace_back("settings.degree", std::to_string(s.degree));
  p.emplace_back("settings.torque_limit", fmt(s.torque_limit));
  p.emplace_back("settings.min_normal_fraction", fmt(s.min_normal_fraction));
  p.emplace_back("settings.friction", fmt(s.friction));
  p.emplace_back("settings.clearance_mid", fmt(s.clearance_mid));
  p.emplace_back("settings.clearance_floor", fmt(s.clearance_floor));
  p.emplace_back("settings.max_eigenvalue", fmt(s.max_eigenvalue));
  p.emplace_back("settings.samples", std::to_string(s.samples));
  p.emplace_back("settings.steps", std::to_string(s.steps));
  p.emplace_back("settings.final_steps", std::to_string(s.final_steps));
  p.emplace_back("settings.final_samples", std::to_string(s.final_samples));
  for (const auto& c : r.constraints) p.emplace_back("constraint." + c.name, fmt(c.value));
  return f;
}

}  // namespace rcbf::walking
