#pragma once
// Fixed-capacity Eigen matrices: runtime size <= a compile-time capacity, inline storage, never
// allocate (Eigen's MaxRows/MaxCols template arguments). Objects this big belong in static
// storage or members, not on the stack (EIGEN_STACK_ALLOCATION_LIMIT=0 is set for that reason).
//
// Eigen asserts (or, with assertions off, silently corrupts) when resized beyond capacity:
// resize through resize_checked(), which refuses with kCapacityExceeded and leaves m unchanged.
#include <Eigen/Core>
#include <cmath>

#include "fw/core/status.hpp"

namespace cocarry::core {

template <typename S, int MaxRows, int MaxCols>
using FixedCapacityMatrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, MaxRows, MaxCols>;

template <typename S, int MaxRows>
using FixedCapacityVector = Eigen::Matrix<S, Eigen::Dynamic, 1, Eigen::ColMajor, MaxRows, 1>;

template <typename S, int MaxCols>
using FixedCapacityRowVector = Eigen::Matrix<S, 1, Eigen::Dynamic, Eigen::RowMajor, 1, MaxCols>;

/// Resizes m to rows x cols when both are within its capacity (contents unspecified afterwards,
/// as for Eigen's resize). kCapacityExceeded (m unchanged) otherwise, kInvalidInput when negative
/// or when a fixed dimension would have to change.
template <typename Derived>
[[nodiscard]] Status resize_checked(Eigen::PlainObjectBase<Derived>& m, Eigen::Index rows, Eigen::Index cols) {
  using M = Eigen::PlainObjectBase<Derived>;
  if (rows < 0 || cols < 0) return Status::kInvalidInput;
  if (M::RowsAtCompileTime != Eigen::Dynamic && rows != M::RowsAtCompileTime) return Status::kInvalidInput;
  if (M::ColsAtCompileTime != Eigen::Dynamic && cols != M::ColsAtCompileTime) return Status::kInvalidInput;
  if (M::MaxRowsAtCompileTime != Eigen::Dynamic && rows > M::MaxRowsAtCompileTime) return Status::kCapacityExceeded;
  if (M::MaxColsAtCompileTime != Eigen::Dynamic && cols > M::MaxColsAtCompileTime) return Status::kCapacityExceeded;
  if (M::MaxSizeAtCompileTime != Eigen::Dynamic && rows * cols > M::MaxSizeAtCompileTime) {
    return Status::kCapacityExceeded;
  }
  m.resize(rows, cols);
  return Status::kOk;
}

/// Vector form: resizes a fixed-capacity column or row vector to n entries.
template <typename Derived>
[[nodiscard]] Status resize_checked(Eigen::PlainObjectBase<Derived>& v, Eigen::Index n) {
  using M = Eigen::PlainObjectBase<Derived>;
  static_assert(M::IsVectorAtCompileTime, "resize_checked(v, n) is for vectors");
  return M::ColsAtCompileTime == 1 ? resize_checked(v, n, 1) : resize_checked(v, 1, n);
}

/// True when every coefficient is finite (no NaN, no Inf): the input check of firmware calls.
/// Unlike Eigen's allFinite() (which tests x - x == 0) this also works for Fixed64, whose
/// saturated values are its infinities: isfinite is found by ADL for every scalar.
template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  using std::isfinite;
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!isfinite(m.coeff(i, j))) return false;
    }
  }
  return true;
}

}  // namespace cocarry::core
