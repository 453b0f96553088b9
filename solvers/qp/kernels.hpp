#pragma once
// Vector kernels of the QP solver over raw arrays. float/double go through Eigen's packet
// code (Map expressions: no products, so no temporaries and no heap); any other scalar
// (fixed point) takes the plain loops.
#include <Eigen/Core>

#include "solvers/qp/scalar_traits.hpp"

namespace cocarry::qp::kernels {

template <typename S>
using VecMap = Eigen::Map<Eigen::Matrix<S, Eigen::Dynamic, 1>>;
template <typename S>
using ConstVecMap = Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>>;

/// a'b over n entries.
template <typename S>
inline S dot(const S* a, const S* b, int n) {
  if constexpr (ScalarTraits<S>::kVectorise) {
    return ConstVecMap<S>(a, n).dot(ConstVecMap<S>(b, n));
  } else {
    S acc = S(0);
    for (int i = 0; i < n; ++i) acc += a[i] * b[i];
    return acc;
  }
}

/// y += alpha x.
template <typename S>
inline void axpy(S alpha, const S* x, S* y, int n) {
  if constexpr (ScalarTraits<S>::kVectorise) {
    VecMap<S>(y, n) += alpha * ConstVecMap<S>(x, n);
  } else {
    for (int i = 0; i < n; ++i) y[i] += alpha * x[i];
  }
}

/// y = alpha x.
template <typename S>
inline void scale_copy(S alpha, const S* x, S* y, int n) {
  if constexpr (ScalarTraits<S>::kVectorise) {
    VecMap<S>(y, n) = alpha * ConstVecMap<S>(x, n);
  } else {
    for (int i = 0; i < n; ++i) y[i] = alpha * x[i];
  }
}

template <typename S>
inline void copy(const S* x, S* y, int n) {
  for (int i = 0; i < n; ++i) y[i] = x[i];
}

template <typename S>
inline void fill(S v, S* y, int n) {
  for (int i = 0; i < n; ++i) y[i] = v;
}

/// Plane rotation of two vectors: (a, b) <- (c a + s b, -s a + c b).
template <typename S>
inline void rotate(S c, S s, S* a, S* b, int n) {
  for (int i = 0; i < n; ++i) {
    const S ai = a[i];
    const S bi = b[i];
    a[i] = c * ai + s * bi;
    b[i] = c * bi - s * ai;
  }
}

}  // namespace cocarry::qp::kernels
