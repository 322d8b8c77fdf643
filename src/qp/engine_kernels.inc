// Part 1 of the engine (solver_engine.inc): the four-double vector type and the kernels built on it, the
// matrix-vector products (Mt v, R^-1 d), dot products and axpys of the padded v-space vectors.
namespace {
// Four doubles: one register in the AVX2 + FMA build (a GCC vector type), two SSE2 registers in the generic one (a
// pair of two-double vector types: GCC lowers a 32-byte vector type without AVX through the stack, which made the
// generic build 10-30 % slower, measured). Loads and stores go through memcpy, so no alignment is assumed (the
// workspace is 64-byte aligned and its padded columns start on multiples of four, so they do not straddle cache
// lines). Lane l of an accumulator is the partial sum s_l of a four-way unrolled scalar loop.
#if RCBF_QP_ENGINE_NATIVE_V4
typedef double V4 __attribute__((vector_size(32)));
[[gnu::always_inline]] inline V4 ld4(const double* p) {
  V4 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
[[gnu::always_inline]] inline void st4(double* p, V4 x) { std::memcpy(p, &x, sizeof x); }
#else
typedef double V2 __attribute__((vector_size(16)));
struct V4 {
  V2 lo, hi;
  double operator[](int i) const { return i < 2 ? lo[i] : hi[i - 2]; }
};
[[gnu::always_inline]] inline V4 operator+(V4 x, V4 y) { return {x.lo + y.lo, x.hi + y.hi}; }
[[gnu::always_inline]] inline V4 operator-(V4 x, V4 y) { return {x.lo - y.lo, x.hi - y.hi}; }
[[gnu::always_inline]] inline V4 operator*(V4 x, V4 y) { return {x.lo * y.lo, x.hi * y.hi}; }
[[gnu::always_inline]] inline V4 operator*(V4 x, double a) { return {x.lo * a, x.hi * a}; }
[[gnu::always_inline]] inline V4 operator*(double a, V4 x) { return {a * x.lo, a * x.hi}; }
[[gnu::always_inline]] inline V4& operator+=(V4& x, V4 y) { return x = x + y; }
// One copy per half: a copy of the whole struct went through the stack.
[[gnu::always_inline]] inline V4 ld4(const double* p) {
  V4 r;
  std::memcpy(&r.lo, p, sizeof r.lo);
  std::memcpy(&r.hi, p + 2, sizeof r.hi);
  return r;
}
[[gnu::always_inline]] inline void st4(double* p, V4 x) {
  std::memcpy(p, &x.lo, sizeof x.lo);
  std::memcpy(p + 2, &x.hi, sizeof x.hi);
}
#endif
[[gnu::always_inline]] inline double hsum(V4 s) { return (s[0] + s[2]) + (s[1] + s[3]); }

// y = A x for a column-major rows x cols matrix A with leading dimension lda; up to four columns per sweep.
void matVec(const double* __restrict A, int rows, Eigen::Index lda, int cols, const double* __restrict x,
            double* __restrict y) {
  for (int i = 0; i < rows; ++i) y[i] = 0.0;
  int k = 0;
  for (; k + 3 < cols; k += 4) {
    const double* __restrict c0 = A + k * lda;
    const double* __restrict c1 = c0 + lda;
    const double* __restrict c2 = c1 + lda;
    const double* __restrict c3 = c2 + lda;
    const double xa = x[k], xb = x[k + 1], xc = x[k + 2], xd = x[k + 3];
    for (int i = 0; i < rows; ++i) y[i] += (c0[i] * xa + c1[i] * xb) + (c2[i] * xc + c3[i] * xd);
  }
  if (k + 1 < cols) {
    const double* __restrict c0 = A + k * lda;
    const double* __restrict c1 = c0 + lda;
    const double xa = x[k], xb = x[k + 1];
    for (int i = 0; i < rows; ++i) y[i] += c0[i] * xa + c1[i] * xb;
    k += 2;
  }
  if (k < cols) {
    const double* __restrict c0 = A + k * lda;
    const double xa = x[k];
    for (int i = 0; i < rows; ++i) y[i] += c0[i] * xa;
  }
}

// matVec for rows a multiple of 4 (and the columns' starts a multiple of 4 apart): whole blocks of four rows,
// no remainder loops.
void matVec4(const double* __restrict A, int rows, Eigen::Index lda, int cols, const double* __restrict x,
             double* __restrict y) {
  for (int i = 0; i < rows; ++i) y[i] = 0.0;
  int k = 0;
  for (; k + 3 < cols; k += 4) {
    const double* __restrict c0 = A + k * lda;
    const double* __restrict c1 = c0 + lda;
    const double* __restrict c2 = c1 + lda;
    const double* __restrict c3 = c2 + lda;
    const double xa = x[k], xb = x[k + 1], xc = x[k + 2], xd = x[k + 3];
    for (int i = 0; i < rows; i += 4)
      st4(y + i, ld4(y + i) + ((ld4(c0 + i) * xa + ld4(c1 + i) * xb) + (ld4(c2 + i) * xc + ld4(c3 + i) * xd)));
  }
  for (; k + 1 < cols; k += 2) {
    const double* __restrict c0 = A + k * lda;
    const double* __restrict c1 = c0 + lda;
    const double xa = x[k], xb = x[k + 1];
    for (int i = 0; i < rows; i += 4) st4(y + i, ld4(y + i) + (ld4(c0 + i) * xa + ld4(c1 + i) * xb));
  }
  if (k < cols) {
    const double* __restrict c0 = A + k * lda;
    const double xa = x[k];
    for (int i = 0; i < rows; i += 4) st4(y + i, ld4(y + i) + ld4(c0 + i) * xa);
  }
}

// Dot products keep four independent partial sums (the compiler may not reassociate one running sum).
// Padded kernels: the v-space vectors (Q's columns, m, mp, v) have nn = n rounded up to a multiple of 4 entries,
// zero beyond n, so these loops need no remainder handling (four lanes per step, two SSE2 operations).
inline double dotP(const double* __restrict a, const double* __restrict b, int nn) {
  V4 s = {};
  for (int i = 0; i < nn; i += 4) s += ld4(a + i) * ld4(b + i);
  return hsum(s);
}

// a'b for unpadded vectors (four partial sums and a remainder).
inline double dot(const double* __restrict a, const double* __restrict b, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 3 < n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < n; ++i) s0 += a[i] * b[i];
  return (s0 + s2) + (s1 + s3);
}

// y += a x (padded).
inline void axpyP(double* __restrict y, double a, const double* __restrict x, int nn) {
  for (int i = 0; i < nn; i += 4) st4(y + i, ld4(y + i) + a * ld4(x + i));
}

// c_k = Q_k'a for k < q (columns of Q with leading dimension ld), two columns per sweep over a.
void dotColumns(const double* __restrict Q, Eigen::Index ld, int nn, int q, const double* __restrict a,
                double* __restrict c) {
  int k = 0;
  for (; k + 1 < q; k += 2) {
    const double* __restrict q0 = Q + k * ld;
    const double* __restrict q1 = q0 + ld;
    V4 s = {}, t = {};
    for (int i = 0; i < nn; i += 4) {
      const V4 ai = ld4(a + i);
      s += ld4(q0 + i) * ai;
      t += ld4(q1 + i) * ai;
    }
    c[k] = hsum(s);
    c[k + 1] = hsum(t);
  }
  if (k < q) c[k] = dotP(Q + k * ld, a, nn);
}
}  // namespace
