#pragma once
// Goldfarb-Idnani dual active-set method (Goldfarb & Idnani 1983), dense, allocation-free.
//
// Notation (scaled problem, see equilibrate()): every constraint is written n'x >= b
// (a row's lower side: n = c, b = l; its upper side: n = -c, b = -u; a bound: n = +-e_i).
// H = L L', J = L^-T Q, and the q active normals N satisfy J'N = [R; 0] with R upper
// triangular. J1 = first q columns of J, J2 = the others. The iterate is always the
// minimiser over the active constraints held as equalities, with multipliers u >= 0 for
// the inequalities: H x + g = N u (dual feasible). Each iteration adds the most violated
// constraint p (primal step z = J2 J2' n_p, dual step r = R^-1 J1' n_p), dropping a
// blocking one when its multiplier reaches zero first.
//
// Adding a constraint: one Householder reflection of J2 (instead of n-q Givens rotations).
// Since z = J2 d2 is already known, the reflection J2 v = z + sigma |d2| J2 e1 costs no extra
// product, so an add is one rank-1 update of J2. Dropping a constraint: Givens rotations
// restore R (upper Hessenberg after the column removal) and rotate the same columns of J.
#include <cstdint>

#include "solvers/qp/dense_qp_core.hpp"
#include "solvers/qp/kernels.hpp"
#include "solvers/qp/scalar_traits.hpp"

namespace cocarry::qp::detail {

namespace code {
// Constraint code in the active list: index * 8 + kind * 2 + side.
enum Kind : std::int32_t { kEq = 0, kRow = 1, kBound = 2 };
constexpr std::int32_t make(Kind kind, int index, int side) { return index * 8 + kind * 2 + side; }
constexpr int index(std::int32_t c) { return c / 8; }
constexpr Kind kind(std::int32_t c) { return static_cast<Kind>((c % 8) / 2); }
constexpr int side(std::int32_t c) { return c % 2; }  // 0: lower side (n = +c), 1: upper (n = -c)
}  // namespace code

template <typename S>
class GoldfarbIdnani {
 public:
  using T = ScalarTraits<S>;

  GoldfarbIdnani(const ProblemView<S>& p, WorkspaceView<S>& w, const Settings& s)
      : p_(p), w_(w), st_(*w.state), set_(s), n_(p.n) {
    const S eps = T::epsilon();
    tol_primal_ = max_s(T::from_double(s.primal_tolerance), S(16) * eps);
    tol_dep_ = max_s(max_s(T::from_double(s.dependence_tolerance), S(256) * eps * eps), S(16) * T::tiny());
    tol_pd_ = max_s(T::from_double(s.pd_tolerance), S(16) * eps);
    tol_dual_ = tol_primal_;
    tiny_ = T::tiny();
  }

  QpStatus run(std::uint8_t change, SolutionView<S>& out, Info& info);

 private:
  static S max_s(S a, S b) { return a > b ? a : b; }
  static S abs_s(S a) { return a < S(0) ? -a : a; }
  // 1 / R_jj kept beside R: the substitutions multiply (no division on their dependency chain).
  void set_r_diag(int j, S v) {
    w_.R[j * n_ + j] = v;
    w_.R_inv_diag[j] = abs_s(v) > tiny_ ? S(1) / v : S(0);
  }

  // --- input checks and scaling ----------------------------------------------------------
  bool sizes_ok() const;
  bool data_ok(bool check_matrices) const;
  QpStatus factorise();   // scaling of columns, Hs, Cholesky, J0
  void scale_rows();      // As, Cs, row scales (after the column scaling)
  // --- constraint access -----------------------------------------------------------------
  const S* row_ptr(std::int32_t c) const {
    return code::kind(c) == code::kEq ? w_.As + code::index(c) * n_ : w_.Cs + code::index(c) * n_;
  }
  S normal_sq(std::int32_t c) const {  // |n|^2: 1 for bounds and (equilibrated) rows
    if (code::kind(c) == code::kBound) return S(1);
    return kernels::dot(row_ptr(c), row_ptr(c), n_);
  }
  S sign_of(std::int32_t c) const { return code::side(c) == 0 ? S(1) : S(-1); }
  S rhs_of(std::int32_t c) const;    // b of n'x >= b (scaled)
  S value_of(std::int32_t c) const;  // n'x at the current iterate (scaled)
  void normal_dot_J(std::int32_t c, S* d) const;  // d = J' n
  void mark(std::int32_t c, std::uint8_t state_value);
  void set_masks(int entry, std::uint8_t open_sides) {  // violation-search masks of one entry
    w_.mlo[entry] = (open_sides & kLower) ? S(1) : S(0);
    w_.mhi[entry] = (open_sides & kUpper) ? S(1) : S(0);
  }
  // --- factorisation updates -------------------------------------------------------------
  // Householder + R column; with next_row != nullptr also d_next = J_new' next_row (fused).
  bool add_direction(std::int32_t c, const S* d, const S* z_or_null, const S* next_row = nullptr,
                     S* d_next = nullptr);
  bool drop(int k);                                                    // remove active entry k
  bool add_without_step(std::int32_t c);  // used to rebuild a warm-start / equality set
  // Adds codes(0), codes(1), ... (count of them, codes(k) a constraint code) without steps,
  // skipping dependent ones; each add's pass over J2 also yields the next one's d.
  template <typename Codes>
  void add_without_steps(const Codes& codes, int count);
  // --- sub-problem -----------------------------------------------------------------------
  bool solve_active_subproblem();  // x, mult from J, R and the active right-hand sides
  bool solve_eqp(const S* grad, const S* rhs, S* x, S* u);  // the same for any gradient / rhs
  bool refine();
  bool back_substitute(const S* rhs, S* out) const;  // R out = rhs
  bool forward_substitute(const S* rhs, S* out) const;  // R' out = rhs
  void compute_slacks();
  std::int32_t most_violated(S* violation) const;
  QpStatus iterate(Info& info);
  void write_solution(SolutionView<S>& out, Info& info);
  bool sides_exist(std::int32_t c) const;

  const ProblemView<S>& p_;
  WorkspaceView<S>& w_;
  WorkspaceState& st_;
  const Settings& set_;
  const int n_;
  S tol_primal_, tol_dep_, tol_pd_, tol_dual_, tiny_;
  int iterations_ = 0;
};

// ------------------------------------------------------------------------------------------
template <typename S>
bool GoldfarbIdnani<S>::sizes_ok() const {
  return p_.n >= 1 && p_.n <= w_.max_n && p_.neq >= 0 && p_.neq <= w_.max_eq && p_.m >= 0 && p_.m <= w_.max_ineq;
}

template <typename S>
bool GoldfarbIdnani<S>::data_ok(bool check_matrices) const {
  const int n = n_;
  if (check_matrices) {
    if (!kernels::all_usable(p_.H, n * n)) return false;
    if (!kernels::all_usable(p_.A, p_.neq * n)) return false;
    if (!kernels::all_usable(p_.C, p_.m * n)) return false;
  }
  if (!kernels::all_usable(p_.g, n) || !kernels::all_usable(p_.b, p_.neq)) return false;
  for (int i = 0; i < p_.m; ++i) {
    const std::uint8_t f = p_.row_flags[i];
    if (f > kBoth) return false;
    if ((f & kLower) && !T::is_usable(p_.l[i])) return false;
    if ((f & kUpper) && !T::is_usable(p_.u[i])) return false;
    if (f == kBoth && p_.l[i] > p_.u[i]) return false;
  }
  for (int i = 0; i < n; ++i) {
    const std::uint8_t f = p_.bound_flags[i];
    if (f > kBoth) return false;
    if ((f & kLower) && !T::is_usable(p_.xl[i])) return false;
    if ((f & kUpper) && !T::is_usable(p_.xu[i])) return false;
    if (f == kBoth && p_.xl[i] > p_.xu[i]) return false;
  }
  return true;
}

// Column equilibration: D = diag(H + rho I)^-1/2 so that Hs = D (H + rho I) D has a unit
// diagonal (|Hs_ij| <= 1 for a PD H). Then Cholesky Hs = L L' and J0 = L^-T.
template <typename S>
QpStatus GoldfarbIdnani<S>::factorise() {
  const int n = n_;
  const S rho = T::from_double(set_.regularization);
  S* D = w_.col_scale;
  for (int i = 0; i < n; ++i) {
    const S hii = p_.H[i * n + i] + rho;
    if (!(hii > tiny_)) return QpStatus::kNotPositiveDefinite;
    D[i] = set_.equilibrate ? S(1) / T::sqrt(hii) : S(1);
  }
  S* Hs = w_.Hs;
  for (int j = 0; j < n; ++j) {
    // Lower part of column j from the vector boundary below j (the few entries above the
    // diagonal that this also scales are never read).
    const int j0 = j - j % kernels::kRowAlign<S>;
    kernels::mul_elementwise(p_.H + j * n + j0, D + j0, Hs + j * n + j0, n - j0);
    kernels::scale_copy(D[j], Hs + j * n + j0, Hs + j * n + j0, n - j0);
    Hs[j * n + j] = D[j] * (p_.H[j * n + j] + rho) * D[j];
  }
  // Left-looking Cholesky, one GEMV per column: L(j:n, j) = Hs(j:n, j) - L(j:n, 0:j) L(j, 0:j)'.
  S* L = w_.L;
  S* row = w_.t;
  for (int j = 0; j < n; ++j) {
    S* Lj = L + j * n;
    for (int k = 0; k < j; ++k) row[k] = L[k * n + j];
    // The GEMV starts at the vector boundary j0 <= j so that its rows need no scalar tail
    // (n a multiple of the width): rows j0..j-1 are computed into scratch and discarded.
    const int j0 = j - j % kernels::kRowAlign<S>;
    S* col = w_.e;  // 4 n scratch, free during the factorisation
    kernels::copy(Hs + j * n + j0, col, n - j0);
    kernels::mat_vec_sub_ld(L + j0, n, n - j0, j, row, col);
    kernels::copy(col + (j - j0), Lj + j, n - j);
    const S pivot = Lj[j];
    if (!(pivot > tol_pd_ * Hs[j * n + j]) || !(pivot > tiny_)) return QpStatus::kNotPositiveDefinite;
    // Smallest relative pivot: about 1 / cond(Hs), decides whether to refine (run()).
    const double ratio = T::to_double(pivot / Hs[j * n + j]);
    if (j == 0 || ratio < st_.min_pivot_ratio) st_.min_pivot_ratio = ratio;
    const S ljj = T::sqrt(pivot);
    Lj[j] = ljj;
    if (j + 1 < n) kernels::scale_copy(S(1) / ljj, Lj + j + 1, Lj + j + 1, n - j - 1);
  }
  // J0 = L^-T (upper triangular), column by column: L' J0 = I gives
  // J0(0:i, i) = -J0(0:i, 0:i) L(i, 0:i)' / L_ii and J0(i, i) = 1 / L_ii.
  S* J0 = w_.J0;
  kernels::fill(S(0), J0, n * n);
  for (int i = 0; i < n; ++i) {
    const S inv = S(1) / L[i * n + i];  // L_ii > 0 checked above
    S* col = J0 + i * n;
    for (int k = 0; k < i; ++k) row[k] = L[k * n + i] * inv;
    // Rows i..ceil(i) of the strictly lower (zero) part are included so that the GEMV has
    // no scalar tail: J0(r, 0:i) = 0 for r >= i leaves those entries 0.
    const int rows = kernels::round_up_rows<S>(i) < n ? kernels::round_up_rows<S>(i) : n;
    kernels::mat_vec_sub_ld(J0, n, rows, i, row, col);
    col[i] = inv;
  }
  return QpStatus::kOptimal;
}

// Row equilibration: after the column scaling every row gets unit 2-norm (scale 1 for an
// all-zero row, which then only needs its bounds to contain 0).
template <typename S>
void GoldfarbIdnani<S>::scale_rows() {
  const int n = n_;
  const S* D = w_.col_scale;
  // One row with headroom checks: squares out of range (or a scalar without headroom, fixed
  // point) divide by the largest entry first.
  auto scale_one = [&](S* as) {
    S rs = S(1);
    S sq = kernels::dot(as, as, n);
    if (!T::kVectorise || !T::is_usable(sq)) {
      const S mx = kernels::max_abs(as, n);
      if (!(mx > tiny_)) return rs;  // all-zero row: scale 1
      const S inv_mx = S(1) / mx;
      kernels::scale_copy(inv_mx, as, as, n);
      rs = inv_mx;
      sq = kernels::dot(as, as, n);
    }
    if (sq > tiny_) {
      const S inv_nrm = S(1) / T::sqrt(sq);
      kernels::scale_copy(inv_nrm, as, as, n);
      rs *= inv_nrm;
    }
    return rs;
  };
  auto scale = [&](const S* src, S* dst, S* row_scale, int rows) {
    for (int i = 0; i < rows; ++i) kernels::mul_elementwise(src + i * n, D, dst + i * n, n);
    if (!set_.equilibrate) {
      kernels::fill(S(1), row_scale, rows);
      return;
    }
    if constexpr (!T::kVectorise) {
      for (int i = 0; i < rows; ++i) row_scale[i] = scale_one(dst + i * n);
    } else {
      // Squared norms first, then the independent square roots / divisions back to back
      // (their latencies overlap), then one scaling pass per row.
      for (int i = 0; i < rows; ++i) row_scale[i] = kernels::dot(dst + i * n, dst + i * n, n);
      for (int i = 0; i < rows; ++i) {
        const S sq = row_scale[i];
        if (!T::is_usable(sq)) {
          row_scale[i] = scale_one(dst + i * n);  // scaled here already
          continue;
        }
        row_scale[i] = sq > tiny_ ? S(1) / T::sqrt(sq) : S(1);
        kernels::scale_copy(row_scale[i], dst + i * n, dst + i * n, n);
      }
    }
  };
  scale(p_.A, w_.As, w_.eq_scale, p_.neq);
  scale(p_.C, w_.Cs, w_.row_scale, p_.m);
  // Transposed copy: the constraint values C~ x~ of every iteration become a register-blocked
  // column sweep (no horizontal sums), see kernels::mat_vec_ld.
  kernels::transpose(w_.Cs, n, p_.m, n, w_.CsT, p_.m);
}

// Rows and bounds read the scaled sides run() stores in lo / hi before any use.
template <typename S>
S GoldfarbIdnani<S>::rhs_of(std::int32_t c) const {
  const int i = code::index(c);
  switch (code::kind(c)) {
    case code::kEq: return p_.b[i] * w_.eq_scale[i];
    case code::kRow: return code::side(c) == 0 ? w_.lo[i] : -w_.hi[i];
    case code::kBound: return code::side(c) == 0 ? w_.lo[p_.m + i] : -w_.hi[p_.m + i];
  }
  return S(0);
}

template <typename S>
S GoldfarbIdnani<S>::value_of(std::int32_t c) const {
  if (code::kind(c) == code::kBound) return sign_of(c) * w_.x[code::index(c)];
  return sign_of(c) * kernels::dot(row_ptr(c), w_.x, n_);
}

template <typename S>
void GoldfarbIdnani<S>::normal_dot_J(std::int32_t c, S* d) const {
  const int n = n_;
  const S sg = sign_of(c);
  if (code::kind(c) == code::kBound) {
    const int i = code::index(c);
    for (int j = 0; j < n; ++j) d[j] = sg * w_.J[j * n + i];
    return;
  }
  kernels::mat_t_vec(w_.J, n, n, row_ptr(c), d);
  if (sg < S(0))
    for (int j = 0; j < n; ++j) d[j] = -d[j];
}

template <typename S>
bool GoldfarbIdnani<S>::sides_exist(std::int32_t c) const {
  const int i = code::index(c);
  const std::uint8_t want = code::side(c) == 0 ? kLower : kUpper;
  switch (code::kind(c)) {
    case code::kEq: return i < p_.neq;
    case code::kRow: return i < p_.m && (p_.row_flags[i] & want) != 0;
    case code::kBound: return i < n_ && (p_.bound_flags[i] & want) != 0;
  }
  return false;
}

template <typename S>
void GoldfarbIdnani<S>::mark(std::int32_t c, std::uint8_t v) {
  const int i = code::index(c);
  if (code::kind(c) == code::kRow) {
    w_.row_state[i] = v;
    set_masks(i, v != 0 ? std::uint8_t{kFree} : p_.row_flags[i]);
  }
  if (code::kind(c) == code::kBound) {
    w_.bound_state[i] = v;
    set_masks(p_.m + i, v != 0 ? std::uint8_t{kFree} : p_.bound_flags[i]);
  }
}

// Append constraint c whose d = J'n is known. z_or_null = J2 d2 when the caller has it.
template <typename S>
bool GoldfarbIdnani<S>::add_direction(std::int32_t c, const S* d, const S* z_or_null, const S* next_row,
                                      S* d_next) {
  const int n = n_;
  const int q = st_.q;
  S d2sq = S(0);
  for (int j = q; j < n; ++j) d2sq += d[j] * d[j];
  const S nrm = T::sqrt(d2sq);
  const S d0 = d[q];
  const S sigma = d0 < S(0) ? S(-1) : S(1);
  const S den = nrm * (nrm + abs_s(d0));
  if (!(den > tiny_)) return false;
  const S beta = S(1) / den;
  // w = J2 v with v = d2 + sigma |d2| e1.
  S* wv = w_.t;
  S* J = w_.J;
  if (z_or_null != nullptr) {
    kernels::copy(z_or_null, wv, n);
  } else {
    kernels::mat_vec(J + q * n, n, n - q, d + q, wv);
  }
  kernels::axpy(sigma * nrm, J + q * n, wv, n);
  // J2 <- J2 - (beta w) v', v = d2 + sigma |d2| e1.
  kernels::scale_copy(beta, wv, wv, n);
  S* v = w_.rhs;  // scratch, rhs is rebuilt by every sub-problem solve
  kernels::copy(d + q, v, n - q);
  v[0] += sigma * nrm;
  if (next_row != nullptr) {
    // The next constraint is already known: its d = J'n for the updated columns comes out of
    // the same pass over J2 (J1 is unchanged by the reflection).
    kernels::mat_t_vec(J, n, q, next_row, d_next);
    kernels::rank1_sub_dot(J + q * n, n, n - q, wv, v, next_row, d_next + q);
  } else {
    kernels::rank1_sub(J + q * n, n, n - q, wv, v);
  }
  // New column of R: [d1; -sigma |d2|].
  S* Rq = w_.R + q * n;
  for (int i = 0; i < q; ++i) Rq[i] = d[i];
  set_r_diag(q, -sigma * nrm);
  w_.active[q] = c;
  st_.q = q + 1;
  mark(c, static_cast<std::uint8_t>(code::side(c) == 0 ? kLower : kUpper));
  return true;
}

// Remove active entry k: shift the columns of R left, then Givens rotations on rows
// (j, j+1) of R and columns (j, j+1) of J bring R back to upper triangular form.
template <typename S>
bool GoldfarbIdnani<S>::drop(int k) {
  const int n = n_;
  const int q = st_.q;
  mark(w_.active[k], 0);
  S* R = w_.R;
  for (int j = k; j + 1 < q; ++j) {
    kernels::copy(R + (j + 1) * n, R + j * n, j + 2);
    w_.active[j] = w_.active[j + 1];
    w_.mult[j] = w_.mult[j + 1];
  }
  for (int j = k; j + 1 < q; ++j) {
    const S a = R[j * n + j];
    const S b = R[j * n + j + 1];
    const S mx = max_s(abs_s(a), abs_s(b));
    if (!(mx > tiny_)) return false;
    const S an = a / mx;
    const S bn = b / mx;
    const S h = mx * T::sqrt(an * an + bn * bn);
    const S c = a / h;
    const S s = b / h;
    set_r_diag(j, h);
    R[j * n + j + 1] = S(0);
    for (int col = j + 1; col + 1 < q; ++col) {
      const S rj = R[col * n + j];
      const S rj1 = R[col * n + j + 1];
      R[col * n + j] = c * rj + s * rj1;
      R[col * n + j + 1] = c * rj1 - s * rj;
    }
    kernels::rotate(c, s, w_.J + j * n, w_.J + (j + 1) * n, n);
  }
  st_.q = q - 1;
  return true;
}

template <typename S>
bool GoldfarbIdnani<S>::add_without_step(std::int32_t c) {
  S* d = w_.d;
  normal_dot_J(c, d);
  S d2sq = S(0);
  for (int j = st_.q; j < n_; ++j) d2sq += d[j] * d[j];
  // Rows are unit norm after scaling; a bound normal is e_i: |n|^2 = 1 (or the row's own norm
  // when equilibration is off).
  if (st_.q >= n_ || !(d2sq > tol_dep_ * normal_sq(c))) return false;  // dependent: not added
  return add_direction(c, d, nullptr);
}

template <typename S>
template <typename Codes>
void GoldfarbIdnani<S>::add_without_steps(const Codes& codes, int count) {
  S* d = w_.d;
  S* d_next = w_.r;  // free until the first sub-problem solve
  bool d_known = false;
  for (int k = 0; k < count; ++k) {
    const std::int32_t c = codes(k);
    if (!d_known) normal_dot_J(c, d);
    d_known = false;
    S d2sq = S(0);
    for (int j = st_.q; j < n_; ++j) d2sq += d[j] * d[j];
    if (st_.q >= n_ || !(d2sq > tol_dep_ * normal_sq(c))) continue;  // dependent: not added
    const std::int32_t next = k + 1 < count ? codes(k + 1) : std::int32_t{-1};
    const bool fuse = next >= 0 && code::kind(next) != code::kBound;
    if (!add_direction(c, d, nullptr, fuse ? row_ptr(next) : nullptr, fuse ? d_next : nullptr)) continue;
    if (fuse) {
      if (sign_of(next) < S(0))
        for (int j = 0; j < n_; ++j) d_next[j] = -d_next[j];
      S* tmp = d;
      d = d_next;
      d_next = tmp;
      d_known = true;
    }
  }
}

template <typename S>
bool GoldfarbIdnani<S>::back_substitute(const S* rhs, S* out) const {
  // Column-oriented: contiguous columns of R.
  const int n = n_;
  const S* R = w_.R;
  kernels::copy(rhs, out, st_.q);
  for (int j = st_.q - 1; j >= 0; --j) {
    const S rjj = R[j * n + j];
    if (!(abs_s(rjj) > tiny_)) return false;
    out[j] *= w_.R_inv_diag[j];
    if (j > 0) kernels::axpy(-out[j], R + j * n, out, j);
  }
  return true;
}

template <typename S>
bool GoldfarbIdnani<S>::forward_substitute(const S* rhs, S* out) const {
  const int n = n_;
  const S* R = w_.R;
  for (int i = 0; i < st_.q; ++i) {
    const S rii = R[i * n + i];
    if (!(abs_s(rii) > tiny_)) return false;
    out[i] = (rhs[i] - kernels::dot(R + i * n, out, i)) * w_.R_inv_diag[i];
  }
  return true;
}

// Minimiser of 1/2 x'Hx + g'x with the active constraints as equalities:
// x = J1 R^-T b_A - J2 J2' g, and R u = R^-T b_A + J1' g (so that H x + g = N u).
template <typename S>
bool GoldfarbIdnani<S>::solve_eqp(const S* grad, const S* rhs, S* x, S* u) {
  const int n = n_;
  const int q = st_.q;
  S* y = w_.z;   // J' grad
  S* w1 = w_.r;  // R^-T rhs
  kernels::mat_t_vec(w_.J, n, n, grad, y);
  if (!forward_substitute(rhs, w1)) return false;
  S* coef = w_.t;  // [w1; -y2]
  for (int k = 0; k < q; ++k) coef[k] = w1[k];
  for (int j = q; j < n; ++j) coef[j] = -y[j];
  kernels::mat_vec(w_.J, n, n, coef, x);
  for (int k = 0; k < q; ++k) w1[k] += y[k];
  return back_substitute(w1, u);
}

template <typename S>
bool GoldfarbIdnani<S>::solve_active_subproblem() {
  for (int k = 0; k < st_.q; ++k) w_.rhs[k] = rhs_of(w_.active[k]);
  return solve_eqp(w_.g, w_.rhs, w_.x, w_.mult);
}

// One step of iterative refinement on the final active set: the residuals of the equality-
// constrained problem, r_d = Hs x + g - N u and r_p = N'x - b, are fed back through the same
// factorisation (min 1/2 e'Hs e + r_d'e s.t. N'e = -r_p), which recovers the digits lost to
// cond(H) (the cond 1e8 case of the tests).
template <typename S>
bool GoldfarbIdnani<S>::refine() {
  const int n = n_;
  const int q = st_.q;
  S* rd = w_.e;
  S* rp = w_.e + n;
  S* dx = w_.e + 2 * n;
  S* du = w_.e + 3 * n;
  // rd = Hs x (lower triangle stored) + g.
  kernels::copy(w_.g, rd, n);
  const S* Hs = w_.Hs;
  for (int j = 0; j < n; ++j) {
    const S* col = Hs + j * n;
    rd[j] += col[j] * w_.x[j];
    if (j + 1 < n) {
      kernels::axpy(w_.x[j], col + j + 1, rd + j + 1, n - j - 1);
      rd[j] += kernels::dot(col + j + 1, w_.x + j + 1, n - j - 1);
    }
  }
  for (int k = 0; k < q; ++k) {
    const std::int32_t c = w_.active[k];
    const S u = w_.mult[k];
    if (code::kind(c) == code::kBound) {
      rd[code::index(c)] -= sign_of(c) * u;
    } else {
      kernels::axpy(-sign_of(c) * u, row_ptr(c), rd, n);
    }
    rp[k] = rhs_of(c) - value_of(c);  // = -(N'x - b)
  }
  if (!solve_eqp(rd, rp, dx, du)) return false;
  for (int i = 0; i < n; ++i) w_.x[i] += dx[i];
  for (int k = 0; k < q; ++k) w_.mult[k] += du[k];
  return true;
}

template <typename S>
void GoldfarbIdnani<S>::compute_slacks() {
  kernels::mat_vec_ld(w_.CsT, p_.m, p_.m, n_, w_.x, w_.slack);
  kernels::copy(w_.x, w_.slack + p_.m, n_);
}

// Most violated inactive side (largest b - n'x above the tolerance), -1 when none.
template <typename S>
std::int32_t GoldfarbIdnani<S>::most_violated(S* violation) const {
  // Rows and bounds in one pass: entries [0, m) are rows (slack = C~ x~), [m, m + n) bounds
  // (slack = x~, copied in by compute_slacks).
  int side = 0;
  const int i = kernels::most_violated(w_.lo, w_.hi, w_.mlo, w_.mhi, w_.slack, w_.viol, p_.m + n_, tol_primal_,
                                       &side, violation);
  if (i < 0) return -1;
  return i < p_.m ? code::make(code::kRow, i, side) : code::make(code::kBound, i - p_.m, side);
}

template <typename S>
QpStatus GoldfarbIdnani<S>::iterate(Info& info) {
  const int n = n_;
  S* d = w_.d;
  S* z = w_.z;
  S* r = w_.r;
  // After a full step the next constraint is chosen before the add (x is final, the added
  // constraint's masks are set first), so that the add's pass over J2 also yields its d.
  bool next_known = false;  // slacks and cp_next are current
  bool d_known = false;     // d = J'n of cp_next
  std::int32_t cp_next = -1;
  for (;;) {
    std::int32_t cp = cp_next;
    if (!next_known) {
      compute_slacks();
      S viol = S(0);
      cp = most_violated(&viol);
    }
    next_known = false;
    if (cp < 0) return QpStatus::kOptimal;
    S sp = value_of(cp) - rhs_of(cp);  // < 0
    const S nsq = normal_sq(cp);
    S up = S(0);                       // multiplier of p while it is being added
    for (;;) {
      if (iterations_ >= set_.max_iterations) return QpStatus::kIterationLimit;
      const int q = st_.q;
      if (!d_known) normal_dot_J(cp, d);
      d_known = false;
      if (!back_substitute(d, r)) return QpStatus::kNumericalFailure;
      S d2sq = S(0);
      for (int j = q; j < n; ++j) d2sq += d[j] * d[j];
      const bool primal = q < n && d2sq > tol_dep_ * nsq;
      if (primal) kernels::mat_vec(w_.J + q * n, n, n - q, d + q, z);
      // Dual step length: the first active inequality multiplier to reach zero.
      int block = -1;
      S t1 = S(0);
      for (int k = st_.q_eq; k < q; ++k) {
        if (r[k] > tiny_) {
          const S ratio = w_.mult[k] / r[k];
          if (block < 0 || ratio < t1) { t1 = ratio; block = k; }
        }
      }
      if (!primal && block < 0) return QpStatus::kInfeasible;
      const S t2 = primal ? -sp / d2sq : S(0);
      const bool full = primal && (block < 0 || t2 <= t1);
      const S step = full ? t2 : t1;
      for (int k = 0; k < q; ++k) w_.mult[k] -= step * r[k];
      up += step;
      if (primal) {
        kernels::axpy(step, z, w_.x, n);
      }
      ++iterations_;
      if (full) {
        mark(cp, static_cast<std::uint8_t>(code::side(cp) == 0 ? kLower : kUpper));
        compute_slacks();
        S viol = S(0);
        cp_next = most_violated(&viol);
        next_known = true;
        const bool fuse = cp_next >= 0 && code::kind(cp_next) != code::kBound;
        if (fuse) {
          // d_next goes to r's buffer (r is rebuilt before its next use), then the roles swap.
          if (!add_direction(cp, d, z, row_ptr(cp_next), r)) return QpStatus::kNumericalFailure;
          if (sign_of(cp_next) < S(0))
            for (int j = 0; j < n; ++j) r[j] = -r[j];
          S* tmp = d;
          d = r;
          r = tmp;
          d_known = true;
        } else {
          if (!add_direction(cp, d, z)) return QpStatus::kNumericalFailure;
        }
        w_.mult[q] = up;
        break;
      }
      if (block >= 0) w_.mult[block] = S(0);
      if (!drop(block)) return QpStatus::kNumericalFailure;
      sp = value_of(cp) - rhs_of(cp);
      if (!(sp < S(0))) {
        // Rounding made p satisfied after the partial step: keep its multiplier only if it is
        // positive by adding it, otherwise leave it out (the outer loop re-checks).
        if (up > S(0) && st_.q < n && add_without_step(cp)) w_.mult[st_.q - 1] = up;
        break;
      }
    }
    info.iterations = iterations_;
  }
}

template <typename S>
void GoldfarbIdnani<S>::write_solution(SolutionView<S>& out, Info& info) {
  const int n = n_;
  const S* D = w_.col_scale;
  for (int i = 0; i < n; ++i) out.x[i] = D[i] * w_.x[i];
  for (int i = 0; i < p_.neq; ++i) out.y[i] = S(0);
  for (int i = 0; i < p_.m; ++i) out.z[i] = S(0);
  for (int i = 0; i < n; ++i) out.w[i] = S(0);
  // Objective from stationarity: 1/2 x'Hx + g'x = 1/2 g'x + 1/2 u'b_A (scaled = original).
  S f = S(0.5) * kernels::dot(w_.g, w_.x, n);
  for (int k = 0; k < st_.q; ++k) {
    const std::int32_t c = w_.active[k];
    const S u = w_.mult[k];
    f += S(0.5) * u * rhs_of(c);
    const int i = code::index(c);
    const S signed_u = code::side(c) == 0 ? -u : u;  // H x + g + N' mult = 0 convention
    switch (code::kind(c)) {
      case code::kEq: out.y[i] = -u * w_.eq_scale[i]; break;
      case code::kRow: out.z[i] = signed_u * w_.row_scale[i]; break;
      case code::kBound: out.w[i] = signed_u / D[i]; break;
    }
  }
  *out.objective = f;
  info.objective = T::to_double(f);
  // Primal residual in original units.
  S worst = S(0);
  for (int i = 0; i < p_.neq; ++i) {
    const S v = kernels::dot(w_.As + i * n, w_.x, n) / w_.eq_scale[i] - p_.b[i];
    worst = max_s(worst, abs_s(v));
  }
  S* row_value = w_.viol;  // C x in original units (scratch)
  kernels::div_elementwise(w_.slack, w_.row_scale, row_value, p_.m);
  for (int i = 0; i < p_.m; ++i) {
    const std::uint8_t f2 = p_.row_flags[i];
    if (f2 == kFree) continue;
    const S v = row_value[i];
    if (f2 & kLower) worst = max_s(worst, p_.l[i] - v);
    if (f2 & kUpper) worst = max_s(worst, v - p_.u[i]);
  }
  for (int i = 0; i < n; ++i) {
    const std::uint8_t f2 = p_.bound_flags[i];
    if (f2 & kLower) worst = max_s(worst, p_.xl[i] - out.x[i]);
    if (f2 & kUpper) worst = max_s(worst, out.x[i] - p_.xu[i]);
  }
  info.primal_residual = T::to_double(worst);
  if (set_.compute_residuals) {
    S dual = S(0);
    for (int i = 0; i < n; ++i) {
      S acc = p_.g[i] + out.w[i];
      for (int j = 0; j < n; ++j) acc += (i >= j ? p_.H[j * n + i] : p_.H[i * n + j]) * out.x[j];
      for (int k = 0; k < p_.neq; ++k) acc += p_.A[k * n + i] * out.y[k];
      for (int k = 0; k < p_.m; ++k) acc += p_.C[k * n + i] * out.z[k];
      dual = max_s(dual, abs_s(acc));
    }
    S comp = S(0);
    for (int i = 0; i < p_.m; ++i) {
      const S v = row_value[i];
      if (out.z[i] < S(0)) comp = max_s(comp, abs_s(out.z[i] * (v - p_.l[i])));
      if (out.z[i] > S(0)) comp = max_s(comp, abs_s(out.z[i] * (p_.u[i] - v)));
    }
    for (int i = 0; i < n; ++i) {
      if (out.w[i] < S(0)) comp = max_s(comp, abs_s(out.w[i] * (out.x[i] - p_.xl[i])));
      if (out.w[i] > S(0)) comp = max_s(comp, abs_s(out.w[i] * (p_.xu[i] - out.x[i])));
    }
    info.dual_residual = T::to_double(dual);
    info.complementarity = T::to_double(comp);
  }
}

template <typename S>
QpStatus GoldfarbIdnani<S>::run(std::uint8_t change, SolutionView<S>& out, Info& info) {
  info = Info{};
  if (!ok(set_.validate()) || !sizes_ok()) return info.status = QpStatus::kInvalidInput;
  const int n = n_;
  const bool same_sizes = st_.n == p_.n && st_.neq == p_.neq && st_.m == p_.m;
  const bool same_options = st_.equilibrated == set_.equilibrate && st_.regularization == set_.regularization;
  if (!same_sizes || !same_options || !st_.scaling_valid || !st_.cholesky_valid) change = kAllChanged;
  if (!same_sizes) st_.guess_count = 0;
  if (!data_ok(change != kVectorsOnly)) return info.status = QpStatus::kInvalidInput;
  if (change & kHessianChanged) change = kAllChanged;  // the column scaling enters the rows too
  if (change != kVectorsOnly) {
    st_.final_valid = false;
    st_.scaling_valid = false;
    st_.cholesky_valid = false;
    st_.n = p_.n;
    st_.neq = p_.neq;
    st_.m = p_.m;
    st_.equilibrated = set_.equilibrate;
    st_.regularization = set_.regularization;
    if (change & kHessianChanged) {
      const QpStatus fs = factorise();
      if (fs != QpStatus::kOptimal) return info.status = fs;
    }
    scale_rows();
    st_.scaling_valid = true;
    st_.cholesky_valid = true;
  } else {
    info.factorisation_reused = true;
  }
  kernels::mul_elementwise(p_.g, w_.col_scale, w_.g, n);
  // Scaled sides for the violation search (absent sides are never read: flags decide).
  kernels::mul_elementwise(p_.l, w_.row_scale, w_.lo, p_.m);
  kernels::mul_elementwise(p_.u, w_.row_scale, w_.hi, p_.m);
  kernels::div_elementwise(p_.xl, w_.col_scale, w_.lo + p_.m, n);
  kernels::div_elementwise(p_.xu, w_.col_scale, w_.hi + p_.m, n);

  // Starting active set.
  const bool reuse_final = set_.warm_start && st_.final_valid;
  st_.final_valid = false;  // J, R are modified from here on
  if (reuse_final) {
    info.active_set_reused = true;
    for (int k = st_.q - 1; k >= st_.q_eq; --k)
      if (!sides_exist(w_.active[k]))
        if (!drop(k)) return info.status = QpStatus::kNumericalFailure;
  } else {
    kernels::copy(w_.J0, w_.J, n * n);
    st_.q = 0;
    for (int i = 0; i < p_.m; ++i) w_.row_state[i] = 0;
    for (int i = 0; i < n; ++i) w_.bound_state[i] = 0;
    add_without_steps([](int i) { return code::make(code::kEq, i, 0); }, p_.neq);
    st_.q_eq = st_.q;
    if (set_.warm_start) {
      int count = 0;
      for (int k = 0; k < st_.guess_count; ++k) {
        const std::int32_t c = w_.guess[k];
        if (code::kind(c) != code::kEq && sides_exist(c)) w_.codes[count++] = c;
      }
      const std::int32_t* codes = w_.codes;
      add_without_steps([codes](int k) { return codes[k]; }, count);
    }
  }
  for (int i = 0; i < p_.m; ++i) set_masks(i, w_.row_state[i] != 0 ? std::uint8_t{kFree} : p_.row_flags[i]);
  for (int i = 0; i < n; ++i) set_masks(p_.m + i, w_.bound_state[i] != 0 ? std::uint8_t{kFree} : p_.bound_flags[i]);
  if (!solve_active_subproblem()) return info.status = QpStatus::kNumericalFailure;
  // Equalities left out as dependent must hold already (they are combinations of the others).
  if (st_.q_eq < p_.neq) {
    for (int i = 0; i < p_.neq; ++i) {
      const S v = kernels::dot(w_.As + i * n, w_.x, n) - p_.b[i] * w_.eq_scale[i];
      if (abs_s(v) > tol_primal_ * S(16)) return info.status = QpStatus::kInfeasible;
    }
  }
  // Warm start: drop active inequalities with negative multipliers until dual feasible.
  for (;;) {
    int worst = -1;
    S most = -tol_dual_;
    for (int k = st_.q_eq; k < st_.q; ++k)
      if (w_.mult[k] < most) { most = w_.mult[k]; worst = k; }
    if (worst < 0) break;
    if (iterations_ >= set_.max_iterations) return info.status = QpStatus::kIterationLimit;
    if (!drop(worst)) return info.status = QpStatus::kNumericalFailure;
    ++iterations_;
    if (!solve_active_subproblem()) return info.status = QpStatus::kNumericalFailure;
  }

  const QpStatus st = iterate(info);
  info.iterations = iterations_;
  info.active_constraints = st_.q;
  if (st != QpStatus::kOptimal) return info.status = st;
  // Refinement only pays when H is ill-conditioned; otherwise the GI iterate is already
  // accurate to a few eps * cond(Hs) and the slacks of the last optimality check are exact.
  if (st_.min_pivot_ratio < set_.refinement_threshold) {
    for (int k = 0; k < set_.refinement_steps; ++k)
      if (!refine()) return info.status = QpStatus::kNumericalFailure;
    if (set_.refinement_steps > 0) compute_slacks();
    info.refined = set_.refinement_steps > 0;
  }
  for (int i = 0; i < n; ++i)
    if (!T::is_usable(w_.x[i])) return info.status = QpStatus::kNumericalFailure;
  for (int k = 0; k < st_.q; ++k)
    if (!T::is_usable(w_.mult[k])) return info.status = QpStatus::kNumericalFailure;
  write_solution(out, info);
  st_.final_valid = true;
  st_.guess_count = st_.q;
  for (int k = 0; k < st_.q; ++k) w_.guess[k] = w_.active[k];
  return info.status = QpStatus::kOptimal;
}

template <typename S>
QpStatus solve_dense(const ProblemView<S>& p, WorkspaceView<S>& ws, const Settings& settings, std::uint8_t change,
                     SolutionView<S>& out, Info& info) {
  if (ws.state == nullptr) {
    info = Info{};
    return info.status = QpStatus::kInvalidInput;
  }
  GoldfarbIdnani<S> solver(p, ws, settings);
  return solver.run(change, out, info);
}

}  // namespace cocarry::qp::detail
