#pragma once
// Capacity-free core of the dense QP solver: raw views over the storage that
// dense_qp.hpp's templates own. Templated on the scalar only, so the firmware library
// instantiates it once per scalar (dense_qp.cpp) for any capacity.
#include <cstdint>

#include "solvers/qp/qp_types.hpp"

namespace cocarry::qp::detail {

/// Read-only view of a problem; see Problem in dense_qp.hpp for the meaning of each field.
template <typename S>
struct ProblemView {
  int n = 0, neq = 0, m = 0;
  const S* H = nullptr;  ///< column-major n x n, leading dimension n; the lower triangle is read
  const S* g = nullptr;
  const S* A = nullptr;  ///< row-major neq x n, leading dimension n
  const S* b = nullptr;
  const S* C = nullptr;  ///< row-major m x n, leading dimension n
  const S* l = nullptr;
  const S* u = nullptr;
  const std::uint8_t* row_flags = nullptr;
  const S* xl = nullptr;
  const S* xu = nullptr;
  const std::uint8_t* bound_flags = nullptr;
};

/// Where a successful solve writes its result (original units).
template <typename S>
struct SolutionView {
  S* x = nullptr;  ///< n
  S* y = nullptr;  ///< neq, equality multipliers
  S* z = nullptr;  ///< m, row multipliers (<= 0 lower side active, >= 0 upper side active)
  S* w = nullptr;  ///< n, simple-bound multipliers (same sign rule)
  S* objective = nullptr;
};

/// Persistent state between solves (sizes of the factorised problem, validity flags).
struct WorkspaceState {
  int n = -1, neq = -1, m = -1;   ///< sizes the stored scaling / factorisation belong to
  bool scaling_valid = false;     ///< col/row scaling and the scaled copies of H, A, C are current
  bool cholesky_valid = false;    ///< L and J0 = L^-T are current
  bool final_valid = false;       ///< J, R and the active list are the final ones of the last success
  bool equilibrated = false;      ///< the scaling was computed with Settings::equilibrate
  double regularization = 0.0;    ///< the regularization L was computed with
  double min_pivot_ratio = 1.0;   ///< min L_jj^2 / Hs_jj of the stored Cholesky (~ 1 / cond)
  int q = 0;                      ///< active constraints in J, R (equalities first)
  int q_eq = 0;                   ///< how many of them are equalities
  int guess_count = 0;            ///< entries in the warm-start list (final list of the last success)
};

/// Mutable view of the workspace arrays; capacities are max_n, max_eq, max_ineq.
template <typename S>
struct WorkspaceView {
  int max_n = 0, max_eq = 0, max_ineq = 0;
  WorkspaceState* state = nullptr;
  S* Hs = nullptr;  ///< scaled H (n*n, column-major), lower triangle used
  S* L = nullptr;   ///< Cholesky factor of Hs (n*n column-major, lower)
  S* J0 = nullptr;  ///< L^-T (n*n column-major)
  S* J = nullptr;   ///< L^-T Q (n*n column-major)
  S* R = nullptr;   ///< upper triangular (n*n column-major, q x q used)
  S* R_inv_diag = nullptr;  ///< n: 1 / R_jj (0 where |R_jj| <= tiny), kept with R
  S* As = nullptr;  ///< scaled equality rows (max_eq*n)
  S* Cs = nullptr;  ///< scaled general rows (max_ineq*n)
  S* CsT = nullptr; ///< the same transposed: column-major m x n, leading dimension m (for C~ x~)
  S* col_scale = nullptr;  ///< n: x = D x~
  S* eq_scale = nullptr;   ///< max_eq
  S* row_scale = nullptr;  ///< max_ineq
  S* x = nullptr;          ///< n, scaled iterate
  S* g = nullptr;          ///< n, scaled gradient
  S* mult = nullptr;       ///< n, multipliers of the active list (GI sign: H x + g = N u)
  S* slack = nullptr;      ///< m + n: C~ x~ of the current iterate, then x~
  S* d = nullptr;          ///< n
  S* z = nullptr;          ///< n
  S* r = nullptr;          ///< n
  S* t = nullptr;          ///< n, scratch
  S* rhs = nullptr;        ///< n, right-hand sides of the active list
  S* lo = nullptr;         ///< m + n: scaled lower sides of the rows, then of the bounds
  S* hi = nullptr;         ///< m + n: scaled upper sides
  S* mlo = nullptr;        ///< m + n: 1 where the lower side exists and the entry is inactive, else 0
  S* mhi = nullptr;        ///< m + n: same for the upper side
  S* viol = nullptr;       ///< m + n: scratch of the violation search
  S* e = nullptr;          ///< 4 n: scratch of the iterative refinement
  std::int32_t* active = nullptr;     ///< n, active list: constraint code (see dense_qp_core_impl.hpp)
  std::int32_t* guess = nullptr;      ///< n, warm-start active list
  std::int32_t* codes = nullptr;      ///< n, scratch list of constraint codes
  std::uint8_t* row_state = nullptr;  ///< max_ineq: 0 inactive, kLower / kUpper active side
  std::uint8_t* bound_state = nullptr;  ///< max_n
};

/// The solver (Goldfarb-Idnani dual active set, see docs/solvers.md). Writes `out` only when
/// the status is kOptimal; fills `info` always.
template <typename S>
QpStatus solve_dense(const ProblemView<S>& p, WorkspaceView<S>& ws, const Settings& settings,
                     std::uint8_t change, SolutionView<S>& out, Info& info);

extern template QpStatus solve_dense<double>(const ProblemView<double>&, WorkspaceView<double>&, const Settings&,
                                             std::uint8_t, SolutionView<double>&, Info&);
extern template QpStatus solve_dense<float>(const ProblemView<float>&, WorkspaceView<float>&, const Settings&,
                                            std::uint8_t, SolutionView<float>&, Info&);

}  // namespace cocarry::qp::detail
