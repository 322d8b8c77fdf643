// Part 5 of the engine (solver_engine.inc): the iterate recomputed from the active set, without the drift of the
// incremental steps: (v, u) from the factorisation (subspaceSolve), x from v (primal), and one step of iterative
// refinement of (x, u) from the raw data (refine).

// The minimiser of the QP restricted to the active constraints held with equality, and its multipliers, with
// the candidate's multiplier held at uc (GI's partial steps): M_A'v = b'_A with v = M_A u + uc m and
// M_A'm = R'd:  w = R^-T b'_A - uc d,  u = R^-1 w,  v = Q1 w + uc m.
void Engine::subspaceSolve(double uc) {
  for (int k = 0; k < q; ++k) r[k] = (bound(act[k], side[k]) - dot(Rc(k), r.data(), k)) * rinv[k];
  if (uc != 0.0)
    for (int k = 0; k < q; ++k) r[k] -= uc * d[k];
  for (int k = 0; k < q; ++k) u[k] = r[k];
  for (int c = q - 1; c >= 0; --c) {  // u = R^-1 r, column-oriented (contiguous columns of R)
    const double* __restrict Rk = Rc(c);
    const double uc_ = u[c] *= rinv[c];
    for (int i = 0; i < c; ++i) u[i] -= Rk[i] * uc_;
  }
  u[q] = uc;
  for (int i = 0; i < nn; ++i) v[i] = 0.0;
  for (int k = 0; k < q; ++k) axpyP(v.data(), r[k], Qc(k), nn);
  if (uc != 0.0) axpyP(v.data(), uc, mq.data(), nn);
}

// x = x0 + L^-T v.
void Engine::primal() {
  for (int i = 0; i < n; ++i) x[i] = v[i];
  ltsolve(x.data());
  for (int i = 0; i < n; ++i) x[i] += x0[i];
}

// One step of iterative refinement of (x, u) for the active set, from the residuals of the raw data (the
// v-space bounds b' = b - n'x0 lose the digits of |n'x0| when x0 is large, i.e. for ill-conditioned H):
// e = L^-1 (H x + g - N u), r_p = b - N'x;  w = R^-T r_p + Q1'e,  u += R^-1 w,  v += Q1 w - e;  x = x0 + L^-T v.
void Engine::refine(const Problem& P) {
  primal();
  const double* H = P.H.data();
  const double* g = P.g.data();
  double* __restrict e = tmp.data();
  double* __restrict nk = sv.data();  // scratch (the scan recomputes sv)
  double* __restrict rp = r.data();
  for (int i = 0; i < n; ++i) e[i] = g[i];
  for (int j = 0; j < n; ++j) {  // e += H x from the lower triangle
    const double* Hj = H + static_cast<Eigen::Index>(j) * n;
    const double xj = x[j];
    double acc = Hj[j] * xj;
    for (int i = j + 1; i < n; ++i) {
      e[i] += Hj[i] * xj;
      acc += Hj[i] * x[i];
    }
    e[j] += acc;
  }
  for (int k = 0; k < q; ++k) {
    const int id = act[k], s = side[k];
    double nx;
    if (id < p + m) {
      const double* a = id < p ? At.data() + static_cast<Eigen::Index>(id) * n : Cm + (id - p);
      const Eigen::Index stride = id < p ? 1 : m;
      nx = 0.0;
      for (int i = 0; i < n; ++i) {
        nk[i] = s * a[i * stride];
        nx += nk[i] * x[i];
      }
      for (int i = 0; i < n; ++i) e[i] -= u[k] * nk[i];
    } else {
      const int j = id - p - m;
      nx = s * x[j];
      e[j] -= u[k] * s;
    }
    rp[k] = (s > 0 ? lo[id] : -hi[id]) - nx;
  }
  for (int i = n; i < nn; ++i) e[i] = 0.0;
  lsolve(e);
  for (int k = 0; k < q; ++k) {  // rp <- R^-T rp
    double acc = rp[k];
    for (int i = 0; i < k; ++i) acc -= Rij(i, k) * rp[i];
    rp[k] = acc / Rij(k, k);
  }
  for (int k = 0; k < q; ++k) rp[k] += dotP(Qc(k), e, nn);
  for (int i = 0; i < nn; ++i) v[i] -= e[i];
  for (int k = 0; k < q; ++k) axpyP(v.data(), rp[k], Qc(k), nn);
  for (int k = q - 1; k >= 0; --k) {  // u += R^-1 w
    double acc = rp[k];
    for (int c2 = k + 1; c2 < q; ++c2) acc -= Rij(k, c2) * rp[c2];
    rp[k] = acc / Rij(k, k);
    u[k] += rp[k];
  }
  primal();
}
