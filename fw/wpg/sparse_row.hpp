#pragma once
// One affine row  a' x + b  with few non-zeros: the condensed MPC (eq. 10) is made of such rows
// (a CoM or ZMP sample depends on the jerks up to that sample, a few footsteps and a few wrench
// components). Objectives are accumulated from them in O(nnz^2), constraints scattered densely.
#include <cstdint>

namespace cocarry::wpg {

inline constexpr int kMaxRowNonZeros = 40;

template <typename S>
struct SparseRow {
  int nnz{0};
  int idx[kMaxRowNonZeros]{};
  S val[kMaxRowNonZeros]{};
  S constant{0};

  /// Appends a coefficient; indices must be distinct (every builder writes each variable once).
  void push(int i, S v) {
    if (nnz < kMaxRowNonZeros) {
      idx[nnz] = i;
      val[nnz] = v;
      ++nnz;
    }
  }
  void scale(S s) {
    for (int i = 0; i < nnz; ++i) val[i] *= s;
    constant *= s;
  }
  /// this += s * other (other's indices must not be in this: used to join disjoint rows).
  void append_scaled(const SparseRow& other, S s) {
    for (int i = 0; i < other.nnz; ++i) push(other.idx[i], s * other.val[i]);
    constant += s * other.constant;
  }
  template <typename Vec>
  S dot(const Vec& x) const {
    S r = constant;
    for (int i = 0; i < nnz; ++i) r += val[i] * x(idx[i]);
    return r;
  }
};

}  // namespace cocarry::wpg
