// Part 3 of the engine (solver_engine.inc): the workspace, and the data of one solve: H = L L', x0 = -H^-1 g, the
// v-space normals Mt = [A; C; I] L^-T, the raw and v-space bounds and the violation thresholds of every constraint.

void Engine::allocate(int n_, int p_, int m_, bool bounds_) {
  nmax = std::max(n_, 1);
  pmax = std::max(p_, 0);
  mmax = std::max(m_, 0);
  bounds = bounds_;
  ld = (nmax + 3) & ~3;
  L.setZero(ld, ld);
  dinv.resize(nmax);
  Mt.resize(static_cast<Eigen::Index>(pmax + 3 + mmax + nmax + 3) * nmax);
  Q.setZero(ld, ld);
  R.setZero(ld, ld);
  rinv.setZero(nmax + 1);
  Ri.setZero(ld, ld);
  q = 0;
  At.resize(nmax, pmax);
  const int nc = pmax + mmax + nmax;
  lo.resize(nc);
  hi.resize(nc);
  slo.resize(nc);
  shi.resize(nc);
  elo.resize(mmax + nmax);
  ehi.resize(mmax + nmax);
  scale.resize(nc);
  tol_lo.resize(nc);
  tol_hi.resize(nc);
  inv_scale.resize(nc);
  sv.resize(mmax + nmax + 3);
  x0.resize(nmax);
  x.resize(nmax);
  v.setZero(ld);
  mq.setZero(ld);
  mp.setZero(ld);
  d.setZero(nmax + 1);
  r.setZero(ld);  // R^-1 d is written up to q rounded up to 4
  u.resize(nmax + 1);
  tmp.resize(std::max({nc, mmax + nmax, ld}));
  state.assign(nc, kInactive);
  act.assign(nmax + 1, 0);
  side.assign(nmax + 1, 0);
  dep_eq.assign(pmax, 0);
  warm.assign(nmax, -1);
  warm_side.assign(nmax, 0);
  res.active_set.reserve(nmax);
  res.x.setZero(nmax);
  res.y.setZero(pmax);
  res.z.setZero(mmax);
  res.w.setZero(nmax);
  res.certificate.setZero(pmax + mmax + nmax);
  last_n = -1;
}

// H = L L' (lower triangle of H) and x0 = -H^-1 g. A diagonal H skips the Cholesky (the controllers' QPs are dense:
// none of the 12 352 recorded walking QPs has a diagonal H).
const char* Engine::factorize(const Problem& P, double zero_tol) {
  const double* H = P.H.data();
  double* Lm = L.data();
  double hmax = 0.0;
  for (int i = 0; i < n; ++i) hmax = std::max(hmax, std::abs(H[i + i * n]));
  h_max = hmax;
  const double pivot_min = zero_tol * std::max(hmax, 1e-300);
  diagonal = true;
  for (int j = 0; j < n && diagonal; ++j)
    for (int i = j + 1; i < n; ++i)
      if (H[i + j * n] != 0.0) {
        diagonal = false;
        break;
      }
  if (diagonal) {
    for (int j = 0; j < n; ++j) {
      const double h = H[j + j * n];
      if (!(h > pivot_min)) return "H: not positive definite (Cholesky pivot <= zero_tol * max|H_ii|)";
      dinv[j] = 1.0 / std::sqrt(h);
      x0[j] = -P.g[j] / h;
    }
    return nullptr;
  }
  for (int j = 0; j < n; ++j) {
    double* Lj = Lm + j * ld;
    for (int i = j; i < n; ++i) Lj[i] = H[i + j * n];
    int k = 0;
    for (; k + 1 < j; k += 2) {  // two previous columns per sweep over column j
      const double* __restrict L0 = Lm + k * ld;
      const double* __restrict L1 = L0 + ld;
      const double f0 = L0[j], f1 = L1[j];
      for (int i = j; i < n; ++i) Lj[i] -= f0 * L0[i] + f1 * L1[i];
    }
    if (k < j) {
      const double* __restrict L0 = Lm + k * ld;
      const double f0 = L0[j];
      for (int i = j; i < n; ++i) Lj[i] -= f0 * L0[i];
    }
    if (!(Lj[j] > pivot_min)) return "H: not positive definite (Cholesky pivot <= zero_tol * max|H_ii|)";
    const double s = std::sqrt(Lj[j]);
    Lj[j] = s;
    const double inv = 1.0 / s;
    dinv[j] = inv;
    for (int i = j + 1; i < n; ++i) Lj[i] *= inv;
  }
  for (int i = 0; i < n; ++i) x0[i] = -P.g[i];
  lsolve(x0.data());
  ltsolve(x0.data());
  return nullptr;
}

// v <- L^-1 v (forward substitution, column by column).
void Engine::lsolve(double* __restrict w) const {
  const double* __restrict di = dinv.data();
  if (diagonal) {
    for (int i = 0; i < n; ++i) w[i] *= di[i];
    return;
  }
  for (int k = 0; k < n; ++k) {
    const double* __restrict Lk = L.data() + static_cast<Eigen::Index>(k) * ld;
    const double wk = w[k] *= di[k];
    for (int i = k + 1; i < n; ++i) w[i] -= Lk[i] * wk;
  }
}

// v <- L^-T v (back substitution with the columns of L).
void Engine::ltsolve(double* __restrict w) const {
  const double* __restrict di = dinv.data();
  if (diagonal) {
    for (int i = 0; i < n; ++i) w[i] *= di[i];
    return;
  }
  for (int j = n - 1; j >= 0; --j) {
    const double* __restrict Lj = L.data() + static_cast<Eigen::Index>(j) * ld;
    double s = w[j];
    for (int k = j + 1; k < n; ++k) s -= Lj[k] * w[k];
    w[j] = s * di[j];
  }
}

// Equality normals into contiguous columns, raw and v-space bounds into tables indexed by id, the violation
// thresholds tol * (||n|| + |bound|) of both sides and 1 / ||n||, and Mt = [A; C; I] L^-T (Mt L' = [A; C; I],
// solved column by column: contiguous axpys of length ldm).
void Engine::loadData(const Problem& P, double tol) {
  const double* A = P.A.data();
  const double* C = P.C.data();
  for (int j = 0; j < p; ++j) {
    double* a = At.data() + j * n;
    for (int k = 0; k < n; ++k) a[k] = A[j + k * p];
    lo[j] = hi[j] = P.b[j];
    slo[j] = shi[j] = P.b[j] - dot(a, x0.data(), n);
    scale[j] = std::sqrt(dot(a, a, n));
  }
  Cm = C;
  const int nb = has_bounds ? n : 0;
  mt = m + nb;
  mt4 = (mt + 3) & ~3;
  p4 = (p + 3) & ~3;
  ldm = p4 + mt4;
  double* __restrict Mv = Mt.data();
  double* __restrict sc = scale.data() + p;
  for (int i = 0; i < m; ++i) sc[i] = 0.0;
  for (int k = 0; k < n; ++k) {  // copy [A; C; I] column by column; row norms of C on the way
    double* __restrict col = Mv + static_cast<Eigen::Index>(k) * ldm;
    const double* __restrict ak = A + static_cast<Eigen::Index>(k) * p;
    const double* __restrict ck = C + static_cast<Eigen::Index>(k) * m;
    for (int i = 0; i < p; ++i) col[i] = ak[i];
    for (int i = p; i < p4; ++i) col[i] = 0.0;
    for (int i = 0; i < m; ++i) {
      col[p4 + i] = ck[i];
      sc[i] += ck[i] * ck[i];
    }
    for (int j = 0; j < mt4 - m; ++j) col[p4 + m + j] = 0.0;  // bounds and padding
    if (nb) col[p4 + m + k] = 1.0;
  }
  if (diagonal) {
    for (int k = 0; k < n; ++k) {
      double* __restrict col = Mv + static_cast<Eigen::Index>(k) * ldm;
      const double f = dinv[k];
      for (int i = 0; i < ldm; i += 4) st4(col + i, ld4(col + i) * f);
    }
  } else {
    const double* Lm = L.data();
    for (int k = 0; k < n; ++k) {  // column k of Mt L' = [A; C; I]: col_k = (B_k - sum_j<k L_kj col_j) / L_kk
      double* __restrict col = Mv + static_cast<Eigen::Index>(k) * ldm;
      int j = 0;
      for (; j + 3 < k; j += 4) {
        const double* Lr = Lm + k;
        const double f0 = Lr[j * ld], f1 = Lr[(j + 1) * ld], f2 = Lr[(j + 2) * ld], f3 = Lr[(j + 3) * ld];
        const double* __restrict c0 = Mv + static_cast<Eigen::Index>(j) * ldm;
        const double* __restrict c1 = c0 + ldm;
        const double* __restrict c2 = c1 + ldm;
        const double* __restrict c3 = c2 + ldm;
        for (int i = 0; i < ldm; i += 4)
          st4(col + i, ld4(col + i) - ((f0 * ld4(c0 + i) + f1 * ld4(c1 + i)) + (f2 * ld4(c2 + i) + f3 * ld4(c3 + i))));
      }
      for (; j + 1 < k; j += 2) {
        const double f0 = Lm[k + static_cast<Eigen::Index>(j) * ld], f1 = Lm[k + static_cast<Eigen::Index>(j + 1) * ld];
        const double* __restrict c0 = Mv + static_cast<Eigen::Index>(j) * ldm;
        const double* __restrict c1 = c0 + ldm;
        for (int i = 0; i < ldm; i += 4) st4(col + i, ld4(col + i) - (f0 * ld4(c0 + i) + f1 * ld4(c1 + i)));
      }
      if (j < k) {
        const double f0 = Lm[k + static_cast<Eigen::Index>(j) * ld];
        const double* __restrict c0 = Mv + static_cast<Eigen::Index>(j) * ldm;
        for (int i = 0; i < ldm; i += 4) st4(col + i, ld4(col + i) - f0 * ld4(c0 + i));
      }
      const double f = dinv[k];
      for (int i = 0; i < ldm; i += 4) st4(col + i, ld4(col + i) * f);
    }
  }
  double* __restrict cx0 = tmp.data();
  if (m) matVec(C, m, m, n, x0.data(), cx0);
  // Per-constraint tables in plain loops over restrict pointers (vectorised: sqrt and division four at a time).
  double* __restrict lo_ = lo.data();
  double* __restrict hi_ = hi.data();
  double* __restrict slo_ = slo.data();
  double* __restrict shi_ = shi.data();
  const double* __restrict pl = P.l.data();
  const double* __restrict pu = P.u.data();
  for (int i = 0; i < m; ++i) {
    sc[i] = std::sqrt(sc[i]);
    lo_[p + i] = pl[i];
    hi_[p + i] = pu[i];
    slo_[p + i] = pl[i] - cx0[i];
    shi_[p + i] = pu[i] - cx0[i];
  }
  if (nb) {
    const double* __restrict x0_ = x0.data();
    for (int k = 0; k < n; ++k) {
      const int id = p + m + k;
      lo_[id] = P.lb.size() ? P.lb[k] : -kInf;
      hi_[id] = P.ub.size() ? P.ub[k] : kInf;
      slo_[id] = lo_[id] - x0_[k];
      shi_[id] = hi_[id] - x0_[k];
      sc[m + k] = 1.0;
    }
  }
  const int nc = p + mt;
  std::fill(state.begin(), state.begin() + nc, kInactive);
  const double* __restrict scl = scale.data();
  double* __restrict tl = tol_lo.data();
  double* __restrict th = tol_hi.data();
  double* __restrict isc = inv_scale.data();
  double smin = h_max, smax = h_max;  // the range of the norms and of max|H_ii|, for badlyScaled()
  for (int id = 0; id < nc; ++id) {
    tl[id] = tol * (scl[id] + std::abs(lo_[id]));
    th[id] = tol * (scl[id] + std::abs(hi_[id]));
    isc[id] = 1.0 / std::max(scl[id], 1e-300);
    smin = std::min(smin, scl[id]);
    smax = std::max(smax, scl[id]);
  }
  scale_min = smin;
  scale_max = smax;
  double* __restrict el = elo.data();
  double* __restrict eh = ehi.data();
  for (int i = 0; i < mt; ++i) {
    el[i] = slo_[p + i] - tl[p + i];
    eh[i] = shi_[p + i] + th[p + i];
  }
}
