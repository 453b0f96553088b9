#pragma once
// Allocation-free dense strictly convex QP solver (public API).
//
//   minimise   1/2 x'Hx + g'x
//   subject to A x = b                      (neq equality rows)
//              l <= C x <= u                (m general rows, each side optional: BoundFlags)
//              xl <= x <= xu                (simple bounds, each side optional: BoundFlags)
//
// Storage has compile-time capacities (kMaxN variables, kMaxEq equalities, kMaxIneq rows);
// runtime sizes n, neq, m <= capacities. Problem, Workspace and Solution are plain objects
// meant for static storage (.bss): a WBC-sized Workspace is a few hundred kB.
//
// Usage (one tick):
//   static Problem<double, 90, 40, 200> qp;  static Workspace<double, 90, 40, 200> ws;
//   static Solution<double, 90, 40, 200> sol;
//   qp.resize(n, neq, m);  qp.H = ...; qp.g = ...; qp.C.row(i) = ...; qp.set_row_upper(i, d);
//   Settings set; set.warm_start = true;
//   Info info;
//   QpStatus st = solve(qp, set, ws, sol, info);           // everything may have changed
//   QpStatus st = solve(qp, set, ws, sol, info, kVectorsOnly);  // same H, A, C: only g, b, bounds
//
// Warm start (Settings::warm_start): the solve starts from the active set of the previous
// successful solve on the same Workspace. With kVectorsOnly the final factorisation of that
// solve (J = L^-T Q, R) is reused as-is, so an unchanged active set costs a few matrix-vector
// products. With kHessianChanged / kConstraintsChanged the affected factorisation is rebuilt
// and the previous active rows are re-added before the dual iterations.
#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "solvers/qp/dense_qp_core.hpp"
#include "solvers/qp/qp_types.hpp"
#include "solvers/qp/scalar_traits.hpp"

namespace cocarry::qp {

namespace detail {
constexpr int at_least_one(int k) { return k > 0 ? k : 1; }
}  // namespace detail

/// Problem data. Fill the used top-left blocks after resize(); entries outside n, neq, m are
/// never read. H must be symmetric; only its lower triangle is read.
template <typename S, int kMaxN, int kMaxEq, int kMaxIneq>
struct Problem {
  static_assert(kMaxN >= 1 && kMaxEq >= 0 && kMaxIneq >= 0, "capacities");
  static constexpr int kCapN = kMaxN;
  static constexpr int kCapEq = detail::at_least_one(kMaxEq);
  static constexpr int kCapIneq = detail::at_least_one(kMaxIneq);

  using MatrixH = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxN, kMaxN>;
  using MatrixA = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kCapEq, kMaxN>;
  using MatrixC = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kCapIneq, kMaxN>;
  using VectorN = Eigen::Matrix<S, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxN, 1>;
  using VectorEq = Eigen::Matrix<S, Eigen::Dynamic, 1, Eigen::ColMajor, kCapEq, 1>;
  using VectorIneq = Eigen::Matrix<S, Eigen::Dynamic, 1, Eigen::ColMajor, kCapIneq, 1>;

  int n = 0, neq = 0, m = 0;
  MatrixH H;    ///< n x n, symmetric positive definite
  VectorN g;    ///< n
  MatrixA A;    ///< neq x n
  VectorEq b;   ///< neq
  MatrixC C;    ///< m x n
  VectorIneq l, u;                           ///< m, used where row_flags says so
  std::array<std::uint8_t, kCapIneq> row_flags{};  ///< BoundFlags per row
  VectorN xl, xu;                            ///< n, used where bound_flags says so
  std::array<std::uint8_t, kMaxN> bound_flags{};   ///< BoundFlags per variable

  /// Set the runtime sizes (never allocates). All rows and bounds become kFree, the
  /// matrices and vectors are zeroed. kCapacityExceeded when a size is over its capacity.
  Status resize(int n_new, int neq_new, int m_new) {
    if (n_new < 1 || neq_new < 0 || m_new < 0) return Status::kInvalidInput;
    if (n_new > kMaxN || neq_new > kMaxEq || m_new > kMaxIneq) return Status::kCapacityExceeded;
    n = n_new;
    neq = neq_new;
    m = m_new;
    H.setZero(n, n);
    g.setZero(n);
    A.setZero(neq, n);
    b.setZero(neq);
    C.setZero(m, n);
    l.setZero(m);
    u.setZero(m);
    xl.setZero(n);
    xu.setZero(n);
    row_flags.fill(kFree);
    bound_flags.fill(kFree);
    return Status::kOk;
  }

  // Rows: l <= C.row(i) x <= u with either side optional. No infinite values are stored.
  void set_row_lower(int i, S lower) { row_flags[idx(i)] = kLower; l(i) = lower; u(i) = S(0); }
  void set_row_upper(int i, S upper) { row_flags[idx(i)] = kUpper; u(i) = upper; l(i) = S(0); }
  void set_row_range(int i, S lower, S upper) { row_flags[idx(i)] = kBoth; l(i) = lower; u(i) = upper; }
  void set_row_free(int i) { row_flags[idx(i)] = kFree; l(i) = S(0); u(i) = S(0); }
  /// Host convenience: +-infinity (or beyond +-ScalarTraits<S>::kInfinityThreshold) means "no side".
  void set_row_bounds_inf(int i, S lower, S upper) {
    const std::uint8_t f = side_flags(lower, upper);
    row_flags[idx(i)] = f;
    l(i) = (f & kLower) ? lower : S(0);
    u(i) = (f & kUpper) ? upper : S(0);
  }

  // Simple bounds on x_i, same conventions.
  void set_var_lower(int i, S lower) { bound_flags[idx(i)] = kLower; xl(i) = lower; xu(i) = S(0); }
  void set_var_upper(int i, S upper) { bound_flags[idx(i)] = kUpper; xu(i) = upper; xl(i) = S(0); }
  void set_var_range(int i, S lower, S upper) { bound_flags[idx(i)] = kBoth; xl(i) = lower; xu(i) = upper; }
  void set_var_free(int i) { bound_flags[idx(i)] = kFree; xl(i) = S(0); xu(i) = S(0); }
  void set_var_bounds_inf(int i, S lower, S upper) {
    const std::uint8_t f = side_flags(lower, upper);
    bound_flags[idx(i)] = f;
    xl(i) = (f & kLower) ? lower : S(0);
    xu(i) = (f & kUpper) ? upper : S(0);
  }

  detail::ProblemView<S> view() const {
    detail::ProblemView<S> v;
    v.n = n; v.neq = neq; v.m = m;
    v.H = H.data(); v.g = g.data(); v.A = A.data(); v.b = b.data(); v.C = C.data();
    v.l = l.data(); v.u = u.data(); v.row_flags = row_flags.data();
    v.xl = xl.data(); v.xu = xu.data(); v.bound_flags = bound_flags.data();
    return v;
  }

 private:
  static std::size_t idx(int i) { return static_cast<std::size_t>(i); }
  static std::uint8_t side_flags(S lower, S upper) {
    std::uint8_t f = kFree;
    if (!ScalarTraits<S>::is_minus_infinity(lower)) f = static_cast<std::uint8_t>(f | kLower);
    if (!ScalarTraits<S>::is_plus_infinity(upper)) f = static_cast<std::uint8_t>(f | kUpper);
    return f;
  }
};

/// Result of the last successful solve (original units). Multiplier signs follow
/// H x + g + A'y + C'z + w = 0: z_i <= 0 when the lower side of row i is active, >= 0 when
/// the upper side is, 0 when inactive; w likewise for simple bounds; y is free.
template <typename S, int kMaxN, int kMaxEq, int kMaxIneq>
struct Solution {
  using P = Problem<S, kMaxN, kMaxEq, kMaxIneq>;
  typename P::VectorN x = P::VectorN::Zero(kMaxN);
  typename P::VectorEq y = P::VectorEq::Zero(P::kCapEq);
  typename P::VectorIneq z = P::VectorIneq::Zero(P::kCapIneq);
  typename P::VectorN w = P::VectorN::Zero(kMaxN);
  S objective = S(0);
  int n = 0, neq = 0, m = 0;  ///< sizes of the problem this solution belongs to
};

/// Solver memory: scaled copies, factorisations, iterate, active set. One per problem
/// stream (the warm start lives here). Contents are private to the solver.
template <typename S, int kMaxN, int kMaxEq, int kMaxIneq>
struct Workspace {
  static constexpr int kCapEq = detail::at_least_one(kMaxEq);
  static constexpr int kCapIneq = detail::at_least_one(kMaxIneq);
  static constexpr int kNN = kMaxN * kMaxN;

  /// Forget the warm start and every stored factorisation (next solve is cold).
  void reset() { state = detail::WorkspaceState{}; }
  const detail::WorkspaceState& status() const { return state; }

  detail::WorkspaceView<S> view() {
    detail::WorkspaceView<S> v;
    v.max_n = kMaxN; v.max_eq = kMaxEq; v.max_ineq = kMaxIneq;
    v.state = &state;
    v.Hs = Hs.data(); v.L = L.data(); v.J0 = J0.data(); v.J = J.data(); v.R = R.data(); v.R_inv_diag = R_inv_diag.data();
    v.As = As.data(); v.Cs = Cs.data(); v.CsT = CsT.data();
    v.col_scale = col_scale.data(); v.eq_scale = eq_scale.data(); v.row_scale = row_scale.data();
    v.x = x.data(); v.g = gs.data(); v.mult = mult.data(); v.slack = slack.data();
    v.d = d.data(); v.z = z.data(); v.r = r.data(); v.t = t.data(); v.rhs = rhs.data();
    v.lo = lo.data(); v.hi = hi.data(); v.mlo = mlo.data(); v.mhi = mhi.data(); v.viol = viol.data(); v.e = e.data();
    v.active = active.data(); v.guess = guess.data(); v.codes = codes.data();
    v.row_state = row_state.data(); v.bound_state = bound_state.data();
    return v;
  }

 private:
  detail::WorkspaceState state{};
  // Cache-line aligned: with n a multiple of the vector width every column starts on a
  // vector boundary, so the kernels' loads never straddle two lines.
  alignas(64) std::array<S, kNN> Hs{};
  alignas(64) std::array<S, kNN> L{};
  alignas(64) std::array<S, kNN> J0{};
  alignas(64) std::array<S, kNN> J{};
  alignas(64) std::array<S, kNN> R{};
  alignas(64) std::array<S, kCapEq * kMaxN> As{};
  alignas(64) std::array<S, kCapIneq * kMaxN> Cs{};
  alignas(64) std::array<S, kCapIneq * kMaxN> CsT{};
  alignas(64) std::array<S, kMaxN> R_inv_diag{}, col_scale{}, x{}, gs{}, mult{}, d{}, z{}, r{}, t{}, rhs{};
  alignas(64) std::array<S, kCapEq> eq_scale{};
  alignas(64) std::array<S, kCapIneq> row_scale{};
  alignas(64) std::array<S, kCapIneq + kMaxN> slack{}, lo{}, hi{}, mlo{}, mhi{}, viol{};
  alignas(64) std::array<S, 4 * kMaxN> e{};
  std::array<std::int32_t, kMaxN> active{}, guess{}, codes{};
  std::array<std::uint8_t, kCapIneq> row_state{};
  std::array<std::uint8_t, kMaxN> bound_state{};
};

/// Solve `problem`. `change` says which matrices differ from the previous solve on `ws`
/// (ProblemChange mask; ignored, i.e. treated as kAllChanged, when sizes changed or nothing
/// is stored yet). Returns info.status. Writes `solution` only when the status is kOptimal.
/// Never allocates; bounded by settings.max_iterations.
template <typename S, int kMaxN, int kMaxEq, int kMaxIneq>
QpStatus solve(const Problem<S, kMaxN, kMaxEq, kMaxIneq>& problem, const Settings& settings,
               Workspace<S, kMaxN, kMaxEq, kMaxIneq>& ws, Solution<S, kMaxN, kMaxEq, kMaxIneq>& solution,
               Info& info, std::uint8_t change = kAllChanged) {
  const detail::ProblemView<S> pv = problem.view();
  detail::WorkspaceView<S> wv = ws.view();
  // Solve into the workspace-side buffers of `solution` only through the view: the core
  // writes them only on success, so a failure leaves the caller's solution intact.
  detail::SolutionView<S> out;
  out.x = solution.x.data(); out.y = solution.y.data(); out.z = solution.z.data();
  out.w = solution.w.data(); out.objective = &solution.objective;
  const QpStatus st = detail::solve_dense<S>(pv, wv, settings, change, out, info);
  if (st == QpStatus::kOptimal) {
    solution.n = problem.n; solution.neq = problem.neq; solution.m = problem.m;
  }
  return st;
}

}  // namespace cocarry::qp
