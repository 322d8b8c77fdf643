// Part 4 of the engine (solver_engine.inc): the factorisation of the active set, M_A = Q1 R with R^-1 kept beside R.
// A candidate is projected on the active span (prepare, project: Gram-Schmidt), joins it (append) and leaves it
// (dropFromFactor: plane reflections on R, R^-1, Q1 and d); direction() is the dual step r = R^-1 d.

// Candidate (id, s): mq = its v-space normal m, dn2 = ||m||^2, d = Q1'm and mp = m - Q1 d (its part outside
// the active span), zn = ||mp||^2. Classical Gram-Schmidt, repeated once when less than 1 % of ||m||^2 lies
// outside the span (cancellation: the first pass leaves mp off orthogonal by ~eps ||m|| / ||mp||).
void Engine::prepare(int id, int s) {
  double* __restrict m_ = mq.data();
  const double* row = Mt.data() + (id < p ? id : p4 + (id - p));
  double s2 = 0.0;
  for (int k = 0; k < n; ++k) {
    m_[k] = s * row[static_cast<Eigen::Index>(k) * ldm];
    s2 += m_[k] * m_[k];
  }
  for (int k = n; k < nn; ++k) m_[k] = 0.0;
  dn2 = s2;
  double* __restrict dv = d.data();
  double* __restrict w = mp.data();
  dotColumns(Q.data(), ld, nn, q, m_, dv);
  if (q >= n) {  // Q1 spans the whole space: m is dependent, mp = 0 (no projection, no re-orthogonalisation)
    for (int i = 0; i < nn; ++i) w[i] = 0.0;
    zn = 0.0;
    return;
  }
  project(m_, dv);
  if (q > 0 && zn <= 1e-2 * dn2) {
    double* __restrict c = r.data();  // scratch: r is recomputed by direction()
    dotColumns(Q.data(), ld, nn, q, w, c);
    project(w, c);
    for (int k = 0; k < q; ++k) dv[k] += c[k];
  }
}

// mp = a - Q1 c and zn = ||mp||^2 (a may alias mp).
void Engine::project(const double* a, const double* c) {
  double* __restrict w = mp.data();
  if (a != w)
    for (int i = 0; i < nn; ++i) w[i] = a[i];
  int k = 0;
  for (; k + 1 < q; k += 2) {
    const double* __restrict Q0 = Qc(k);
    const double* __restrict Q1 = Q0 + ld;
    const double c0 = c[k], c1 = c[k + 1];
    for (int i = 0; i < nn; i += 4) st4(w + i, ld4(w + i) - (ld4(Q0 + i) * c0 + ld4(Q1 + i) * c1));
  }
  if (k < q) axpyP(w, -c[k], Qc(k), nn);
  zn = dotP(w, w, nn);
}

// Dual direction r = R^-1 d (rows up to q rounded up to 4, zero beyond q).
void Engine::direction() { matVec4(Ri.data(), (q + 3) & ~3, ld, q, d.data(), r.data()); }

// The candidate joins the active set: column q of R is [d; ||mp||], column q of Q is mp / ||mp||, and
// R^-1 gains the column [-R^-1 d / h; 1 / h]. r = R^-1 d is computed unless it is current.
void Engine::append(bool r_current) {
  if (!r_current) direction();
  const double h = std::sqrt(zn), inv = 1.0 / h;
  double* Rq = Rc(q);
  for (int i = 0; i < q; ++i) Rq[i] = d[i];
  Rq[q] = h;
  rinv[q] = inv;
  double* Riq = Ric(q);
  for (int i = 0; i < q; ++i) Riq[i] = -r[i] * inv;
  Riq[q] = inv;
  double* Qq = Qc(q);
  for (int i = 0; i < nn; i += 4) st4(Qq + i, ld4(mp.data() + i) * inv);
  ++q;
}

// Removes active constraint k (factor position): shifts R's columns and the multipliers u (including the
// pending multiplier u[q]), then restores R to upper-triangular form with plane reflections, applied to
// R^-1, to the columns of Q and to d = Q1'm. With a pending candidate, the column rotated out of the span joins its part
// outside the span: mp += d[q] Q_q (exact: Q1 d is unchanged by the rotations).
void Engine::dropFromFactor(int k, bool candidate) {
  deactivate(act[k]);
  for (int i = k; i < q - 1; ++i) {
    act[i] = act[i + 1];
    side[i] = side[i + 1];
    u[i] = u[i + 1];
  }
  // Columns k+1..q-1 of R move left by one: one contiguous block (zeros below the subdiagonal move along).
  if (k < q - 1) std::memmove(Rc(k), Rc(k + 1), sizeof(double) * static_cast<size_t>(q - 1 - k) * ld);
  // R_new = G (R without column k) with the reflections G_j below, so R_new^-1 = (R^-1 without row k) G_k G_k+1 ...
  // without its last column: row k of R^-1 leaves (columns k+1.. move up by one row), the same reflections act on
  // its columns j, j+1, and column q-1 is cleared at the end.
  for (int c = k + 1; c < q; ++c) {
    double* col = Ric(c);
    for (int i = k; i < c; ++i) col[i] = col[i + 1];
    col[c] = 0.0;
  }
  Ric(k)[k] = 0.0;  // column k keeps rows 0..k-1 only
  u[q - 1] = u[q];
  u[q] = 0.0;
  std::memset(Rc(q - 1), 0, sizeof(double) * ld);
  --q;
  for (int j = k; j < q; ++j) {
    double cc = Rij(j, j), ss = Rij(j + 1, j);
    const double h = std::sqrt(cc * cc + ss * ss);
    if (h == 0.0) {
      rinv[j] = kInf;
      continue;
    }
    // The reflection [c s; s -c] takes (R_jj, R_j+1,j) to (h, 0), h > 0 (one division, none per entry).
    const double inv = 1.0 / h;
    cc *= inv;
    ss *= inv;
    Rij(j + 1, j) = 0.0;
    Rij(j, j) = h;
    rinv[j] = inv;
    for (int c = j + 1; c < q; ++c) {
      const double t1 = Rij(j, c), t2 = Rij(j + 1, c);
      Rij(j, c) = t1 * cc + t2 * ss;
      Rij(j + 1, c) = t1 * ss - t2 * cc;
    }
    double* __restrict Q0 = Qc(j);
    double* __restrict Q1 = Qc(j + 1);
    for (int row = 0; row < nn; row += 4) {
      const V4 t1 = ld4(Q0 + row), t2 = ld4(Q1 + row);
      st4(Q0 + row, t1 * cc + t2 * ss);
      st4(Q1 + row, t1 * ss - t2 * cc);
    }
    double* __restrict I0 = Ric(j);
    double* __restrict I1 = Ric(j + 1);
    for (int row = 0; row <= j; ++row) {  // columns j, j+1 of R^-1 without row k: nonzero in rows 0..j
      const double t1 = I0[row], t2 = I1[row];
      I0[row] = t1 * cc + t2 * ss;
      I1[row] = t1 * ss - t2 * cc;
    }
    const double t1 = d[j], t2 = d[j + 1];
    d[j] = t1 * cc + t2 * ss;
    d[j + 1] = t1 * ss - t2 * cc;
  }
  std::memset(Ric(q), 0, sizeof(double) * ld);  // the last column belongs to the removed dimension
  if (!candidate) return;
  const double* __restrict Qq = Qc(q);
  double* __restrict w = mp.data();
  axpyP(w, d[q], Qq, nn);
  zn = dotP(w, w, nn);
}
