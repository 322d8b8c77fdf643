// Part 6 of the engine (solver_engine.inc): solve(), the dual active-set method of Goldfarb and Idnani in the
// v-space, and its steps in the order it takes them.

// Start (GI step 0): the unconstrained minimiser x0 (v = 0, no active constraint); the equalities enter and never
// leave, then, on a warm start, the previous solution's inequalities, dropped again while a multiplier is negative.
// The loop: step 1 picks the most violated constraint; steps 2-3 step onto it along the primal direction mp and the
// dual one r, each partial step dropping the inequality whose multiplier blocks, until a full step makes it active.
// No violated constraint left: the iterate is recomputed from the active set (and the scan repeated if that leaves
// a negative multiplier), x recovered from v, and the result filled in from the raw data.
const Result& Engine::solve(const Problem& P, const Settings& S) {
  res.iterations = 0;
  res.active_set.clear();
  if (const char* msg = validate(P)) return reject(Status::InvalidInput, msg);
  const int n_warm = beginSolve(P, S.warm_start);
  if (const char* msg = factorize(P, S.zero_tol)) return reject(Status::NonConvex, msg);
  loadData(P, S.feasibility_tol);
  if (!equilibrating && badlyScaled()) {
    const int e = equilibrate(P);
    if (e == 1) return solveEquilibrated(P, S);
    if (e == 2)
      return reject(Status::Inaccurate,
                    "a side of a row is beyond the doubles once the row is scaled to unit size: no double x meets it");
  }
  clearActiveSet();
  if (const int bad = addEqualities(S); bad >= 0) {
    certificate(bad >> 1, (bad & 1) ? -1 : 1);
    primal();
    finish(P, Status::PrimalInfeasible);
    return res;
  }
  const int q_eq = q;
  addWarmStart(n_warm, S.dependency_tol);
  dropNegativeMultipliers(q_eq);
  const Status status = activeSetLoop(P, S, q_eq);
  recoverPrimal(P, status);
  const char* inaccurate = finish(P, status);
  if (status == Status::Solved && inaccurate) {
    res.status = Status::Inaccurate;
    res.message = inaccurate;
    return res;
  }
  if (status == Status::Solved) rememberActiveSet(q_eq);
  return res;
}

// Input that solve() refuses: x and the multipliers untouched, no warm start from here.
const Result& Engine::reject(Status status, const char* msg) {
  res.status = status;
  res.message = msg;
  last_n = -1;
  return res;
}

// The sizes of this problem (the workspace grows if it does not fit) and of the Result. Returns how many
// inequalities of the previous solution a warm start re-adds: 0 for a cold start or when the sizes changed.
int Engine::beginSolve(const Problem& P, bool warm_start) {
  const int n_ = P.n(), p_ = P.p(), m_ = P.m();
  const bool bounds_ = P.lb.size() > 0 || P.ub.size() > 0;
  if (n_ > nmax || p_ > pmax || m_ > mmax || (bounds_ && !bounds))
    allocate(std::max(n_, nmax), std::max(p_, pmax), std::max(m_, mmax), bounds_ || bounds);
  const bool same = n_ == last_n && p_ == last_p && m_ == last_m && bounds_ == last_bounds;
  const int n_warm =
      warm_start && same ? static_cast<int>(std::count_if(warm.begin(), warm.end(), [](int k) { return k >= 0; })) : 0;
  n = n_;
  nn = (n + 3) & ~3;
  p = p_;
  m = m_;
  has_bounds = bounds_;
  last_n = -1;  // invalid until this solve succeeds
  if (res.x.size() != n) res.x.setZero(n);
  if (res.y.size() != p) res.y.setZero(p);
  if (res.z.size() != m) res.z.setZero(m);
  if (res.w.size() != n) res.w.setZero(n);
  if (res.certificate.size() != p + m + n) res.certificate.setZero(p + m + n);
  return n_warm;
}

// No active constraint, v = 0 (x = x0), u = 0; the columns of R^-1 that the previous solve used are cleared.
void Engine::clearActiveSet() {
  for (int k = 0; k < q; ++k) std::memset(Ric(k), 0, sizeof(double) * ld);
  q = 0;
  for (int k = 0; k <= n; ++k) u[k] = 0.0;
  for (int k = 0; k < nn; ++k) v[k] = 0.0;
}

// The equalities enter first, in order; one that depends on the earlier ones is skipped and must hold at their
// minimiser (dependentEquality). Returns -1, or an inconsistent equality and its violated side (as there).
int Engine::addEqualities(const Settings& S) {
  int ndep = 0;
  for (int j = 0; j < p; ++j) {
    prepare(j, 1);
    if (!dependent(S.dependency_tol))
      addToActiveSet(j, 1, false);
    else
      dep_eq[ndep++] = j;
  }
  if (ndep == 0) return -1;
  if (ndep < p) dep_eq[ndep] = -1;
  return dependentEquality();
}

// Equality phase check: every equality skipped as dependent must hold at the equality-constrained minimiser.
// Returns an inconsistent one as (j << 1) | (1 if its violated side is the upper one), leaving r = R^-1 Q1'm for
// its certificate; else -1.
int Engine::dependentEquality() {
  subspaceSolve();
  for (int t = 0; t < static_cast<int>(dep_eq.size()); ++t) {
    const int j = dep_eq[t];
    if (j < 0) break;
    prepare(j, 1);
    double val = 0.0;
    for (int k = 0; k < n; ++k) val += mq[k] * v[k];
    const double res_j = val - slo[j];  // = a'x - b
    if (std::abs(res_j) <= tol_lo[j]) continue;  // tol * (||a_j|| + |b_j|), from loadData
    const int s = res_j > 0 ? -1 : 1;  // the side that x violates: s a'x >= s b fails
    if (s < 0)
      for (int k = 0; k < q; ++k) d[k] = -d[k];
    direction();
    return (j << 1) | (s > 0 ? 0 : 1);
  }
  return -1;
}

// Warm start: the previous solution's active inequalities re-enter, except those now dependent on the active set
// or whose side became infinite.
void Engine::addWarmStart(int n_warm, double dependency_tol) {
  for (int t = 0; t < n_warm; ++t) {
    const int id = warm[t], s = warm_side[t];
    if (state[id] != kInactive || q >= n || !std::isfinite(bound(id, s))) continue;
    prepare(id, s);
    if (dependent(dependency_tol)) continue;
    addToActiveSet(id, s, false);
  }
}

// The dual active-set method starts dual feasible: (v, u) is the minimiser on the active set, and inequalities
// with a negative multiplier leave, the most negative first, until none is left.
void Engine::dropNegativeMultipliers(int q_eq) {
  for (;;) {
    subspaceSolve();
    const int worst = mostNegativeMultiplier(q_eq);
    if (worst < 0) break;
    dropFromFactor(worst, false);
  }
}

// Factor position of the most negative inequality multiplier, -1 if there is none.
int Engine::mostNegativeMultiplier(int q_eq) const {
  int worst = -1;
  double worst_u = 0.0;
  for (int k = q_eq; k < q; ++k)
    if (u[k] < worst_u) worst_u = u[k], worst = k;
  return worst;
}

// GI steps 1-3 until no constraint is violated. Then (v, u) are recomputed from the active set (removing the drift
// of the incremental updates); on a degenerate vertex the recomputed multiplier of a weakly active constraint can
// come out negative: the most negative one is dropped and the scan repeated (at most n times).
Status Engine::activeSetLoop(const Problem& P, const Settings& S, int q_eq) {
  int id = 0, s = 1;
  double slack = 0.0;
  for (int cleanup = 0;; ++cleanup) {
    while (mostViolated(id, s, slack)) {
      const Status status = addViolated(id, s, slack, P, S, q_eq);
      if (status != Status::Solved) return status;
    }
    subspaceSolve();
    const int worst = mostNegativeMultiplier(q_eq);
    if (worst < 0 || cleanup >= n) return Status::Solved;
    dropFromFactor(worst, false);
    subspaceSolve();
  }
}

// Most violated inactive constraint: the largest (violation - threshold) / ||normal|| > 0, where the violation
// of row i is l_i - c_i'x or c_i'x - u_i and the threshold tol * (||c_i|| + |bound|); false if there is none.
// The values n'x - n'x0 of all rows and bounds are Mt v. Branch-free: one pass of max operations.
bool Engine::mostViolated(int& id_out, int& s_out, double& slack_out) {
  matVec4(Mt.data() + p4, mt4, ldm, n, v.data(), sv.data());
  const double* __restrict lov = elo.data();
  const double* __restrict hiv = ehi.data();
  const double* __restrict isc = inv_scale.data() + p;
  const double* __restrict val = sv.data();
  double best = 0.0;
  int best_id = -1;
  for (int i = 0; i < mt; ++i) {
    const double measure = std::max(lov[i] - val[i], val[i] - hiv[i]) * isc[i];  // -inf for active rows
    best_id = measure > best ? i : best_id;
    best = std::max(measure, best);
  }
  if (best_id < 0) return false;
  const bool lower = lov[best_id] - val[best_id] >= val[best_id] - hiv[best_id];
  id_out = p + best_id;
  s_out = lower ? 1 : -1;
  // The side is data-dependent, so a branch on it is hard to predict: both slacks, one picked by index (-2 to -3 %
  // at n = 6, measured).
  const double slacks[2] = {shi[id_out] - val[best_id], val[best_id] - slo[id_out]};
  slack_out = slacks[lower];
  return true;
}

// GI steps 2-3 for the violated constraint (id, s) with slack m'v - b' < 0: the step directions, the step length,
// the step; a partial step drops the blocking inequality and repeats, a full step makes (id, s) active. Returns
// Solved when (id, s) is active or set aside (the scan goes on), else MaxIterations or PrimalInfeasible.
Status Engine::addViolated(int id, int s, double slack, const Problem& P, const Settings& S, int q_eq) {
  u[q] = 0.0;
  prepare(id, s);  // d = Q1'm and mp; kept current through drops by dropFromFactor
  for (;;) {
    if (res.iterations >= S.max_iterations) return Status::MaxIterations;
    ++res.iterations;
    // Step 2(a): the dual direction r = R^-1 d; the primal direction (in v) is mp.
    direction();
    const bool dep = dependent(S.dependency_tol);
    const double threshold = s > 0 ? tol_lo[id] : tol_hi[id];
    // A dependent candidate is stepped onto only through the multipliers of the active set. A violation within 1e4
    // thresholds may be the drift of the incremental steps: if the candidate holds at the refreshed iterate, it is
    // set aside.
    if (dep && u[q] == 0.0 && -slack <= 1e4 * threshold) {
      if (holdsAfterRefresh(P, id, s, threshold, q_eq)) {
        exclude(id);
        return Status::Solved;
      }
      slack = candidateSlack(id, s);
      direction();
    }
    // Step 2(b): the step length.
    const Step step = stepLength(dep, slack, q_eq);
    const double t = std::min(step.t1, step.t2);
    if (t == kInf) {  // dependent with no blocking multiplier: n = N r with r <= 0 on the inequalities
      certificate(id, s);
      return Status::PrimalInfeasible;
    }
    // Step 2(c): the step, full (t2 finite, so the candidate is independent: it joins the active set) or partial
    // (the blocking inequality leaves; the candidate is still violated).
    takeStep(t, dep);
    if (step.t2 <= step.t1) {
      addToActiveSet(id, s, true);
      return Status::Solved;
    }
    dropFromFactor(step.drop, true);
    slack = candidateSlack(id, s);
  }
}

// (v, u) recomputed from the active set and refined from the raw data, the inequality multipliers clamped at 0;
// true if the candidate (id, s) then holds to its threshold.
bool Engine::holdsAfterRefresh(const Problem& P, int id, int s, double threshold, int q_eq) {
  subspaceSolve();
  refine(P);
  for (int k = q_eq; k < q; ++k) u[k] = std::max(u[k], 0.0);
  return rawSlack(id, s) >= -threshold;
}

// t1 keeps the active inequality multipliers >= 0, t2 makes the candidate active (infinite if it is dependent).
// t1 = min u_k / r_k over r_k > 0, compared as u_k rb < ub r_k (no division per row; GCC still compiles the
// comparison to a branch, and the branch-free forms measured were slower at some size, docs/qp.md).
Engine::Step Engine::stepLength(bool dependent, double slack, int q_eq) const {
  double ub = kInf, rb = 1.0;
  int drop = -1;
  for (int k = q_eq; k < q; ++k) {
    const bool smaller = (r[k] > 0.0) & (u[k] * rb < ub * r[k]);
    ub = smaller ? u[k] : ub;
    rb = smaller ? r[k] : rb;
    drop = smaller ? k : drop;
  }
  return {ub / rb, dependent ? kInf : -slack / zn, drop};
}

// The step of length t: u -= t r and the candidate's multiplier u[q] += t (dual), v += t mp unless the candidate
// is dependent (then mp = 0: a step in the dual only).
void Engine::takeStep(double t, bool dependent) {
  for (int k = 0; k < q; ++k) u[k] -= t * r[k];
  u[q] += t;
  if (!dependent) axpyP(v.data(), t, mp.data(), nn);
}

// Farkas certificate for the violated constraint (id, s) whose normal is N r with r_k <= 0 on inequalities:
// lambda = 1 on (id, s), -r_k on the active set; sum lambda n = 0 and sum lambda b > 0. Stored as [y; z; w]
// with the Result sign convention (multiplier = -side * lambda).
void Engine::certificate(int id, int s) {
  const int nc = p + m + n;
  for (int k = 0; k < nc; ++k) res.certificate[k] = 0.0;
  res.certificate[id] = -s * 1.0;
  for (int k = 0; k < q; ++k) res.certificate[act[k]] += side[k] * r[k];
}

// x = x0 + L^-T v. Refinement from the raw data pays when x0 = -H^-1 g is much larger than x (ill-conditioned H):
// the v-space bounds b - n'x0 then lost about log10(|x0| / |x|) digits.
void Engine::recoverPrimal(const Problem& P, Status status) {
  primal();
  if (status != Status::Solved) return;
  double x0max = 0.0, xmax = 0.0;
  for (int i = 0; i < n; ++i) x0max = std::max(x0max, std::abs(x0[i])), xmax = std::max(xmax, std::abs(x[i]));
  if (x0max > 100.0 * (1.0 + xmax)) refine(P);
}

// Fills the multipliers, the active set and the residuals recomputed from the raw data.
const char* Engine::finish(const Problem& P, Status status) {
  res.status = status;
  res.message = "";
  for (int k = 0; k < n; ++k) res.x[k] = x[k];
  res.y.setZero();
  res.z.setZero();
  res.w.setZero();
  res.active_set.clear();
  for (int k = 0; k < q; ++k) {
    const int id = act[k];
    const double t = id >= p ? std::max(u[k], 0.0) : u[k];
    const double mult = -side[k] * t;
    if (id < p) {
      res.y[id] = mult;
    } else if (id < p + m) {
      res.z[id - p] = mult;
      res.active_set.push_back(id - p);
    } else {
      res.w[id - p - m] = mult;
      res.active_set.push_back(id - p);
    }
  }
  // Residuals and objective.
  const double* H = P.H.data();
  double* hx = tmp.data();
  for (int i = 0; i < n; ++i) hx[i] = 0.0;
  // H x from H's lower triangle, the part the solver reads (the same bits as the whole H when H is symmetric).
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    for (int i = 0; i < j; ++i) hx[i] += H[j + i * n] * xj;
    for (int i = j; i < n; ++i) hx[i] += H[i + j * n] * xj;
  }
  double obj = 0.0, dual = 0.0;
  for (int i = 0; i < n; ++i) obj += x[i] * (0.5 * hx[i] + P.g[i]);
  // Stationarity H x + g + A'y + C'z + w; z is zero off the active set, so only active rows contribute.
  double* st = mp.data();
  for (int i = 0; i < n; ++i) st[i] = hx[i] + P.g[i] + res.w[i];
  for (int j = 0; j < p; ++j) {
    const double* a = At.data() + j * n;
    const double yj = res.y[j];
    for (int i = 0; i < n; ++i) st[i] += a[i] * yj;
  }
  for (int k = 0; k < q; ++k) {
    const int i_row = act[k] - p;
    if (i_row < 0 || i_row >= m) continue;
    const double zi = res.z[i_row];
    const double* c = Cm + i_row;
    for (int i = 0; i < n; ++i) st[i] += c[static_cast<Eigen::Index>(i) * m] * zi;
  }
  double nonfinite = obj * 0.0;  // 0 unless x, y, w or an active z is inf or NaN (they all enter st or obj)
  double hmax_ = 0.0, gmax = 0.0, wmax = 0.0, rows = 0.0;
  for (int i = 0; i < n; ++i) {
    dual = std::max(dual, std::abs(st[i]));
    nonfinite += st[i] * 0.0;
    hmax_ = std::max(hmax_, std::abs(hx[i]));
    gmax = std::max(gmax, std::abs(P.g[i]));
    wmax = std::max(wmax, std::abs(res.w[i]));
  }
  // The solver's own check: |H x + g + A'y + C'z + w| <= 1e-6 (1 + |Hx| + |g| + |w| + sum |y_j| ||a_j|| + sum |z_i|
  // ||c_i||), a normwise bound of the terms (O(n + q)). fuzz_qp found Solved results of a nearly singular H
  // (cond 1e13, x fixed by its bounds) whose multipliers missed it by 0.4-1 of the terms; the walking QPs' KKT
  // residuals are ~4e-12 (docs/qp.md), far inside.
  for (int k = 0; k < q; ++k) rows += std::abs(u[k]) * scale[act[k]];
  const char* inaccurate = nullptr;
  if (nonfinite != 0.0)
    inaccurate = kNotFinite;
  else if (!(dual <= 1e-6 * (1.0 + hmax_ + gmax + wmax + rows)))
    inaccurate = "the stationarity residual exceeds 1e-6 of its terms: H too ill-conditioned for doubles";
  double primal = 0.0;
  for (int j = 0; j < p; ++j) {
    const double* a = At.data() + j * n;
    primal = std::max(primal, std::abs(dot(a, x.data(), n) - lo[j]));
  }
  double* cx = sv.data();
  if (m) matVec(Cm, m, m, n, x.data(), cx);
  for (int i = 0; i < m; ++i) primal = std::max({primal, lo[p + i] - cx[i], cx[i] - hi[p + i]});
  const int nb = has_bounds ? n : 0;
  for (int k = 0; k < nb; ++k) primal = std::max({primal, lo[p + m + k] - x[k], x[k] - hi[p + m + k]});
  res.objective = obj;
  res.primal_residual = primal;
  res.dual_residual = dual;
  return inaccurate;
}

// The inequality active set of this solution, for a warm start of the next solve of the same sizes.
void Engine::rememberActiveSet(int q_eq) {
  int k = 0;
  for (int a = q_eq; a < q; ++a, ++k) {
    warm[k] = act[a];
    warm_side[k] = side[a];
  }
  for (; k < static_cast<int>(warm.size()); ++k) warm[k] = -1;
  last_n = n;
  last_p = p;
  last_m = m;
  last_bounds = has_bounds;
}

// eq_problem = P with H, g multiplied by 2^eq_ec and row j of A (C) with its sides by 2^eq_e[j]: the power of two
// that brings max|H_ii| (the row's max|entry|) into [1, 2), for H and for the rows outside the band only (a row with
// entries below ~1e-162 has scale 0: it is told from a zero row by its max|entry|). ldexp, not a product with the
// factor: a subnormal entry needs a power beyond 2^1023. Returns 0 if nothing needs scaling (only zero rows: the
// solve goes on as it started), 1 with the copy in eq_problem, 2 if a side the row must reach overflowed (b, or
// l -> +inf, u -> -inf: 1e300 against a row of entries 1e-300 asks for |x| >= 1e600, fuzz_qp); a side that
// overflowed away from the row (l -> -inf, u -> +inf) is no constraint in doubles and stays infinite; 0 also if
// the copy is invalid otherwise.
int Engine::equilibrate(const Problem& P) {
  constexpr double lo_ok = 0x1p-128, hi_ok = 0x1p128;
  auto power = [](double amax) { return amax > 0.0 ? -std::ilogb(amax) : 0; };
  eq_ec = h_max >= lo_ok && h_max <= hi_ok ? 0 : power(h_max);  // h_max = max|H_ii| (factorize)
  eq_e.assign(p + m, 0);
  bool any = eq_ec != 0;
  for (int id = 0; id < p + m; ++id) {
    if (scale[id] >= lo_ok && scale[id] <= hi_ok) continue;
    const double amax = id < p ? P.A.row(id).cwiseAbs().maxCoeff() : P.C.row(id - p).cwiseAbs().maxCoeff();
    eq_e[id] = power(amax);
    any |= eq_e[id] != 0;
  }
  if (!any) return 0;
  Problem& E = eq_problem;
  E = P;
  auto scaled = [](auto&& block, int e) { block = block.unaryExpr([e](double v) { return std::ldexp(v, e); }); };
  if (eq_ec) scaled(E.H, eq_ec), scaled(E.g, eq_ec);
  for (int j = 0; j < p; ++j)
    if (eq_e[j]) scaled(E.A.row(j), eq_e[j]), E.b[j] = std::ldexp(E.b[j], eq_e[j]);
  for (int i = 0; i < m; ++i)
    if (const int e = eq_e[p + i]) {
      scaled(E.C.row(i), e);
      E.l[i] = std::ldexp(E.l[i], e);
      E.u[i] = std::ldexp(E.u[i], e);
    }
  for (int j = 0; j < p; ++j)
    if (!std::isfinite(E.b[j])) return 2;
  for (int i = 0; i < m; ++i)
    if (E.l[i] == kInf || E.u[i] == -kInf) return 2;
  return validate(E) == nullptr ? 1 : 0;  // e.g. H or g overflowed (an off-diagonal far above max|H_ii|): unscaled
}

// Solves eq_problem and maps its result back to P: with the Lagrangian of the copy, c f(x) + y_E'(F A x - F b) +
// ... (c = 2^eq_ec, F = diag(2^eq_e)), the multipliers of P are y = F y_E / c, z = F z_E / c, w = w_E / c; the
// certificate [F y_E; F z_E; w_E]
// (a Farkas certificate needs no H); the objective and the residuals recomputed from P.
const Result& Engine::solveEquilibrated(const Problem& P, const Settings& S) {
  equilibrating = true;
  solve(eq_problem, S);
  equilibrating = false;
  if (res.status == Status::InvalidInput || res.status == Status::NonConvex || res.status == Status::Inaccurate)
    return res;
  for (int j = 0; j < p; ++j) res.y[j] = std::ldexp(res.y[j], eq_e[j] - eq_ec);
  for (int i = 0; i < m; ++i) res.z[i] = std::ldexp(res.z[i], eq_e[p + i] - eq_ec);
  for (int k = 0; k < n; ++k) res.w[k] = std::ldexp(res.w[k], -eq_ec);
  for (int id = 0; id < p + m; ++id) res.certificate[id] = std::ldexp(res.certificate[id], eq_e[id]);
  const Eigen::VectorXd& x_ = res.x;
  const Eigen::VectorXd hx = P.H.selfadjointView<Eigen::Lower>() * x_;
  res.objective = x_.dot(0.5 * hx + P.g);
  Eigen::VectorXd st = hx + P.g;
  if (has_bounds) st += res.w;
  if (p) st += P.A.transpose() * res.y;
  if (m) st += P.C.transpose() * res.z;
  res.dual_residual = st.cwiseAbs().maxCoeff();
  double primal = 0.0;
  if (p) primal = (P.A * x_ - P.b).cwiseAbs().maxCoeff();
  if (m) {
    const Eigen::VectorXd cx = P.C * x_;
    primal = std::max({primal, (P.l - cx).maxCoeff(), (cx - P.u).maxCoeff()});
  }
  for (int k = 0; k < (has_bounds ? n : 0); ++k) {
    if (P.lb.size()) primal = std::max(primal, P.lb[k] - x_[k]);
    if (P.ub.size()) primal = std::max(primal, x_[k] - P.ub[k]);
  }
  res.primal_residual = primal;
  if (res.status == Status::Solved && !(res.y.allFinite() && res.z.allFinite() && res.w.allFinite())) {
    res.status = Status::Inaccurate;  // a multiplier mapped back beyond the doubles
    res.message = kNotFinite;
  }
  return res;
}
