#pragma once
// Types shared by every instantiation of the dense QP solver: status, settings, info,
// bound flags and the "what changed since the last solve" mask (docs/solvers.md).
#include <cstdint>

#include "fw/core/status.hpp"

namespace cocarry::qp {

/// Outcome of one solve. Only kOptimal writes the Solution; every other status leaves the
/// caller's previous Solution untouched.
enum class [[nodiscard]] QpStatus : std::uint8_t {
  kOptimal = 0,          ///< KKT conditions met to the settings' tolerances
  kInfeasible,           ///< no x satisfies the constraints (inconsistent equalities, empty box, ...)
  kIterationLimit,       ///< Settings::max_iterations active-set changes were not enough
  kNumericalFailure,     ///< a pivot or a division guard tripped during the updates
  kInvalidInput,         ///< NaN/Inf in used data, lower > upper, sizes negative or over capacity, bad settings
  kNotPositiveDefinite,  ///< H (plus Settings::regularization) is not numerically positive definite
};

constexpr const char* to_string(QpStatus s) {
  switch (s) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kNumericalFailure: return "numerical_failure";
    case QpStatus::kInvalidInput: return "invalid_input";
    case QpStatus::kNotPositiveDefinite: return "not_positive_definite";
  }
  return "unknown";
}

/// Map onto the project-wide status (fw/core/status.hpp).
[[nodiscard]] constexpr Status to_status(QpStatus s) {
  switch (s) {
    case QpStatus::kOptimal: return Status::kOk;
    case QpStatus::kInfeasible: return Status::kInfeasible;
    case QpStatus::kIterationLimit: return Status::kIterationLimit;
    case QpStatus::kNumericalFailure: return Status::kNumericalFailure;
    case QpStatus::kInvalidInput: return Status::kInvalidInput;
    case QpStatus::kNotPositiveDefinite: return Status::kInvalidInput;
  }
  return Status::kInvalidInput;
}

/// Which sides of a row l <= c'x <= u (or of a simple bound xl <= x_i <= xu) exist.
/// An absent side is a flag, never an infinite number (fixed-point safe).
enum BoundFlags : std::uint8_t {
  kFree = 0,   ///< no bound: the row is ignored
  kLower = 1,  ///< l <= c'x
  kUpper = 2,  ///< c'x <= u
  kBoth = 3,   ///< l <= c'x <= u (l <= u required; l == u is allowed but an equality row is better)
};

/// What changed since the previous solve on the same Workspace (bit mask). Vectors (g, b, l,
/// u, xl, xu) and bound flags are always re-read. Declaring a matrix unchanged when it did
/// change gives a wrong answer: when in doubt pass kAllChanged.
enum ProblemChange : std::uint8_t {
  kVectorsOnly = 0,         ///< H, A and C are bit-identical to the previous solve
  kHessianChanged = 1,      ///< H changed: refactorise
  kConstraintsChanged = 2,  ///< A or C changed (or n, neq, m changed): rescale the rows
  kAllChanged = 3,
};

/// Solver settings (plain struct, defaults usable as-is). Tolerances are in the scaled
/// problem (unit-diagonal H, unit-norm rows) and are raised internally to a few machine
/// epsilons of the scalar type when set below what the type can resolve.
struct Settings {
  int max_iterations = 1000;      ///< hard cap on active-set changes (adds + drops) per solve
  double primal_tolerance = 1e-10;  ///< a row counts as violated when off by more than this (scaled)
  double dependence_tolerance = 1e-12;  ///< |J2' n|^2 / |n|^2 below this: n depends on the active rows
  double pd_tolerance = 1e-12;    ///< Cholesky pivot (of the unit-diagonal H) below this: not PD
  double regularization = 0.0;    ///< added to diag(H) before factorising (original units); 0 refuses PSD H
  bool equilibrate = true;        ///< column scaling by diag(H)^-1/2, then unit 2-norm rows
  bool warm_start = false;        ///< start from the previous successful solve's active set
  bool compute_residuals = false; ///< fill Info's KKT residuals (costs one H x and one C' z)
  int refinement_steps = 1;       ///< iterative refinement steps on the final active set (0..3)
  /// Refine only when the smallest relative Cholesky pivot (about 1 / cond(H scaled)) is below this.
  double refinement_threshold = 1e-4;

  /// kOk when every field is in range (max_iterations >= 1, tolerances in (0, 1),
  /// regularization >= 0 and finite, refinement_steps in 0..3, refinement_threshold in [0, 1]),
  /// kInvalidInput otherwise.
  [[nodiscard]] Status validate() const {
    const bool tol_ok = primal_tolerance > 0.0 && primal_tolerance < 1.0 && dependence_tolerance > 0.0 &&
                        dependence_tolerance < 1.0 && pd_tolerance > 0.0 && pd_tolerance < 1.0;
    const bool reg_ok = regularization >= 0.0 && regularization < 1e30;  // false for NaN too
    const bool ref_ok = refinement_steps >= 0 && refinement_steps <= 3 && refinement_threshold >= 0.0 &&
                        refinement_threshold <= 1.0;
    return (max_iterations >= 1 && tol_ok && reg_ok && ref_ok) ? Status::kOk : Status::kInvalidInput;
  }
};

/// What happened in one solve. Filled on every call, whatever the status.
struct Info {
  QpStatus status = QpStatus::kInvalidInput;
  int iterations = 0;             ///< active-set changes (adds + drops) in this solve
  int active_constraints = 0;     ///< equalities + active rows + active bounds at the end
  bool factorisation_reused = false;  ///< Cholesky of H reused from the previous solve
  bool active_set_reused = false;     ///< the previous final factorisation (J, R) was reused as-is
  bool refined = false;               ///< iterative refinement ran (ill-conditioned H)
  double objective = 0.0;         ///< 1/2 x'Hx + g'x at the returned x (original units)
  double primal_residual = 0.0;   ///< max violation of equalities, rows and bounds (original units)
  // Filled only with Settings::compute_residuals:
  double dual_residual = 0.0;     ///< ||H x + g + A'y + C'z + w||_inf (original units)
  double complementarity = 0.0;   ///< max |multiplier * slack of its active side|
};

}  // namespace cocarry::qp
