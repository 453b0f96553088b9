#pragma once
// Vector kernels of the QP solver over raw arrays. float/double use GCC/Clang vector
// extensions at the target's native width (AVX-512, AVX, SSE2/NEON), written so that short
// rows (n = 40..100) pay no per-call set-up; targets without a vector unit (Cortex-R5) and
// other scalars (fixed point) take plain loops. Nothing here allocates or calls into Eigen.
#include <cstring>
#include <type_traits>

#include "solvers/qp/scalar_traits.hpp"

namespace cocarry::qp::kernels {

// Native vector width of the build target (bytes); 0 = no SIMD unit for this code (plain loops).
#if defined(__AVX512F__)
constexpr int kSimdBytes = 64;
#elif defined(__AVX__)
constexpr int kSimdBytes = 32;
#elif defined(__SSE2__) || defined(__ARM_NEON) || defined(__aarch64__)
constexpr int kSimdBytes = 16;
#else
constexpr int kSimdBytes = 0;
#endif
#define COCARRY_QP_INLINE inline __attribute__((always_inline))

template <typename S>
struct Simd {
  static constexpr int kBytes = kSimdBytes > 0 ? kSimdBytes : 16;
  static constexpr int kWidth = kBytes / static_cast<int>(sizeof(S));
  typedef S V __attribute__((vector_size(kBytes)));
  static COCARRY_QP_INLINE V load(const S* p) {
    V v;
    std::memcpy(&v, p, sizeof(V));
    return v;
  }
  static COCARRY_QP_INLINE void store(S* p, const V& v) { std::memcpy(p, &v, sizeof(V)); }
  static COCARRY_QP_INLINE V splat(S a) {
    V v;
    for (int i = 0; i < kWidth; ++i) v[i] = a;
    return v;
  }
  /// Sum of the lanes by halving (log2(width) shuffle + add pairs).
  static COCARRY_QP_INLINE S sum(V v) {
    using I = std::conditional_t<sizeof(S) == 8, long long, int>;
    typedef I Mask __attribute__((vector_size(kBytes)));
    if constexpr (kWidth >= 16) {
      Mask m{};
      for (int i = 0; i < kWidth; ++i) m[i] = static_cast<I>((i + 8) % 16);
      v += __builtin_shuffle(v, m);
    }
    if constexpr (kWidth >= 8) {
      Mask m{};
      for (int i = 0; i < kWidth; ++i) m[i] = static_cast<I>((i + 4) % 8 + (i / 8) * 8);
      v += __builtin_shuffle(v, m);
    }
    if constexpr (kWidth >= 4) {
      Mask m{};
      for (int i = 0; i < kWidth; ++i) m[i] = static_cast<I>((i + 2) % 4 + (i / 4) * 4);
      v += __builtin_shuffle(v, m);
    }
    return v[0] + v[1];
  }
};

/// Row granularity of the SIMD kernels (1 for plain loops) and a count rounded up to it.
template <typename S>
constexpr int row_align() {
  if constexpr (ScalarTraits<S>::kVectorise && kSimdBytes > 0) {
    return Simd<S>::kWidth;
  } else {
    return 1;  // plain loops (no vector type exists for this scalar)
  }
}
template <typename S>
constexpr int kRowAlign = row_align<S>();
template <typename S>
constexpr int round_up_rows(int rows) {
  return (rows + kRowAlign<S> - 1) / kRowAlign<S> * kRowAlign<S>;
}

/// The SIMD paths are taken for float/double when the target has a vector unit.
template <typename S>
constexpr bool use_simd() {
  return ScalarTraits<S>::kVectorise && kSimdBytes > 0;
}

/// a'b over n entries.
template <typename S>
inline S dot(const S* a, const S* b, int n) {
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    constexpr int k = W::kWidth;
    int i = 0;
    S acc = S(0);
    if (n >= k) {
      typename W::V va = W::load(a) * W::load(b);
      for (i = k; i + k <= n; i += k) va += W::load(a + i) * W::load(b + i);
      acc = W::sum(va);
    }
    for (; i < n; ++i) acc += a[i] * b[i];
    return acc;
  } else {
    S acc = S(0);
    for (int i = 0; i < n; ++i) acc += a[i] * b[i];
    return acc;
  }
}

/// y += alpha x.
template <typename S>
inline void axpy(S alpha, const S* x, S* y, int n) {
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    constexpr int k = W::kWidth;
    const typename W::V va = W::splat(alpha);
    int i = 0;
    for (; i + k <= n; i += k) W::store(y + i, W::load(y + i) + va * W::load(x + i));
    for (; i < n; ++i) y[i] += alpha * x[i];
  } else {
    for (int i = 0; i < n; ++i) y[i] += alpha * x[i];
  }
}

/// y = alpha x (y may alias x).
template <typename S>
inline void scale_copy(S alpha, const S* x, S* y, int n) {
  int i = 0;
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    const typename W::V va = W::splat(alpha);
    for (; i + W::kWidth <= n; i += W::kWidth) W::store(y + i, va * W::load(x + i));
  }
  for (; i < n; ++i) y[i] = alpha * x[i];
}

template <typename S>
inline void copy(const S* x, S* y, int n) {
  if constexpr (ScalarTraits<S>::kVectorise) {
    if (n > 0) std::memcpy(y, x, sizeof(S) * static_cast<unsigned>(n));
  } else {
    for (int i = 0; i < n; ++i) y[i] = x[i];
  }
}

template <typename S>
inline void fill(S v, S* y, int n) {
  int i = 0;
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    const typename W::V vv = W::splat(v);
    for (; i + W::kWidth <= n; i += W::kWidth) W::store(y + i, vv);
  }
  for (; i < n; ++i) y[i] = v;
}

/// y = x .* s (element-wise).
template <typename S>
inline void mul_elementwise(const S* x, const S* s, S* y, int n) {
  int i = 0;
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    for (; i + W::kWidth <= n; i += W::kWidth) W::store(y + i, W::load(x + i) * W::load(s + i));
  }
  for (; i < n; ++i) y[i] = x[i] * s[i];
}

/// y = x ./ s (element-wise; every s_i is non-zero).
template <typename S>
inline void div_elementwise(const S* x, const S* s, S* y, int n) {
  int i = 0;
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    for (; i + W::kWidth <= n; i += W::kWidth) W::store(y + i, W::load(x + i) / W::load(s + i));
  }
  for (; i < n; ++i) y[i] = x[i] / s[i];
}

/// max |x_i| (0 for n = 0).
template <typename S>
inline S max_abs(const S* x, int n) {
  S m = S(0);
  for (int i = 0; i < n; ++i) {
    const S a = x[i] < S(0) ? -x[i] : x[i];
    if (a > m) m = a;
  }
  return m;
}

/// True when every entry is finite and within the scalar's input range.
template <typename S>
inline bool all_usable(const S* x, int n) {
  if constexpr (ScalarTraits<S>::kVectorise) {
    // A NaN or an infinity propagates into the sum of magnitudes; the sum also bounds each entry.
    S acc = S(0);
    int i = 0;
    if constexpr (use_simd<S>()) {
      using W = Simd<S>;
      const typename W::V zero = W::splat(S(0));
      typename W::V va = zero;
      for (; i + W::kWidth <= n; i += W::kWidth) {
        const typename W::V v = W::load(x + i);
        va += v < zero ? -v : v;
      }
      acc = W::sum(va);
    }
    for (; i < n; ++i) acc += (x[i] < S(0) ? -x[i] : x[i]);
    return ScalarTraits<S>::is_usable(acc);
  } else {
    for (int i = 0; i < n; ++i)
      if (!ScalarTraits<S>::is_usable(x[i])) return false;
    return true;
  }
}

// Matrix kernels take a column-major block (rows x cols) with leading dimension ld.
//
// SIMD layout: the rows are cut into blocks of up to kMaxBlock native vectors whose
// accumulators stay in registers for the whole sweep over the columns (one load and one FMA
// per vector and column, no traffic on y), with two interleaved accumulator sets when a block
// is short so that the FMA latency is hidden. Rows past the last full vector take scalar code.

namespace detail {
constexpr int kMaxBlock = 8;

/// acc[b] = (kAccumulate ? y : 0) + sign * sum_j x_j M(:, j) on NB vectors of rows.
template <typename S, int NB, bool kAccumulate, bool kSubtract>
COCARRY_QP_INLINE void gemv_n_block(const S* M, int ld, int cols, const S* x, S* y) {
  using W = Simd<S>;
  using V = typename W::V;
  constexpr int k = W::kWidth;
  constexpr bool kTwoSets = NB <= 4;  // short blocks: even / odd columns on separate chains
  V a[NB], b[kTwoSets ? NB : 1];
  #pragma GCC unroll 16
  for (int v = 0; v < NB; ++v) a[v] = kAccumulate ? W::load(y + v * k) : W::splat(S(0));
  if constexpr (kTwoSets)
    #pragma GCC unroll 16
    for (int v = 0; v < NB; ++v) b[v] = W::splat(S(0));
  int j = 0;
  if constexpr (kTwoSets) {
    for (; j + 2 <= cols; j += 2) {
      const V x0 = W::splat(x[j]);
      const V x1 = W::splat(x[j + 1]);
      const S* c0 = M + j * ld;
      const S* c1 = c0 + ld;
      #pragma GCC unroll 16
      for (int v = 0; v < NB; ++v) {
        if constexpr (kSubtract) {
          a[v] -= x0 * W::load(c0 + v * k);
          b[v] -= x1 * W::load(c1 + v * k);
        } else {
          a[v] += x0 * W::load(c0 + v * k);
          b[v] += x1 * W::load(c1 + v * k);
        }
      }
    }
  }
  for (; j < cols; ++j) {
    const V xj = W::splat(x[j]);
    const S* c = M + j * ld;
    #pragma GCC unroll 16
    for (int v = 0; v < NB; ++v) {
      if constexpr (kSubtract) {
        a[v] -= xj * W::load(c + v * k);
      } else {
        a[v] += xj * W::load(c + v * k);
      }
    }
  }
  if constexpr (kTwoSets)
    #pragma GCC unroll 16
    for (int v = 0; v < NB; ++v) a[v] += b[v];
  #pragma GCC unroll 16
  for (int v = 0; v < NB; ++v) W::store(y + v * k, a[v]);
}

template <typename S, bool kAccumulate, bool kSubtract>
inline void gemv_n(const S* M, int ld, int rows, int cols, const S* x, S* y) {
  using W = Simd<S>;
  constexpr int k = W::kWidth;
  int i = 0;
  for (; i + kMaxBlock * k <= rows; i += kMaxBlock * k)
    gemv_n_block<S, kMaxBlock, kAccumulate, kSubtract>(M + i, ld, cols, x, y + i);
  switch ((rows - i) / k) {
    case 1: gemv_n_block<S, 1, kAccumulate, kSubtract>(M + i, ld, cols, x, y + i); break;
    case 2: gemv_n_block<S, 2, kAccumulate, kSubtract>(M + i, ld, cols, x, y + i); break;
    case 3: gemv_n_block<S, 3, kAccumulate, kSubtract>(M + i, ld, cols, x, y + i); break;
    case 4: gemv_n_block<S, 4, kAccumulate, kSubtract>(M + i, ld, cols, x, y + i); break;
    case 5: gemv_n_block<S, 5, kAccumulate, kSubtract>(M + i, ld, cols, x, y + i); break;
    case 6: gemv_n_block<S, 6, kAccumulate, kSubtract>(M + i, ld, cols, x, y + i); break;
    case 7: gemv_n_block<S, 7, kAccumulate, kSubtract>(M + i, ld, cols, x, y + i); break;
    default: break;
  }
  i += ((rows - i) / k) * k;
  for (; i < rows; ++i) {  // rows past the last full vector
    S acc = kAccumulate ? y[i] : S(0);
    for (int j = 0; j < cols; ++j) {
      if constexpr (kSubtract) {
        acc -= M[j * ld + i] * x[j];
      } else {
        acc += M[j * ld + i] * x[j];
      }
    }
    y[i] = acc;
  }
}

/// y(0:4) = M(:, 0:4)' x with x held in NB registers.
template <typename S, int NB>
COCARRY_QP_INLINE void gemv_t_block(const S* M, int ld, int cols, const S* x, S* y) {
  using W = Simd<S>;
  using V = typename W::V;
  constexpr int k = W::kWidth;
  V xv[NB];
  #pragma GCC unroll 16
  for (int v = 0; v < NB; ++v) xv[v] = W::load(x + v * k);
  int j = 0;
  for (; j + 4 <= cols; j += 4) {
    const S* c0 = M + j * ld;
    const S* c1 = c0 + ld;
    const S* c2 = c1 + ld;
    const S* c3 = c2 + ld;
    V a0 = xv[0] * W::load(c0), a1 = xv[0] * W::load(c1), a2 = xv[0] * W::load(c2), a3 = xv[0] * W::load(c3);
    #pragma GCC unroll 16
    for (int v = 1; v < NB; ++v) {
      a0 += xv[v] * W::load(c0 + v * k);
      a1 += xv[v] * W::load(c1 + v * k);
      a2 += xv[v] * W::load(c2 + v * k);
      a3 += xv[v] * W::load(c3 + v * k);
    }
    y[j] = W::sum(a0);
    y[j + 1] = W::sum(a1);
    y[j + 2] = W::sum(a2);
    y[j + 3] = W::sum(a3);
  }
  for (; j < cols; ++j) {
    const S* c = M + j * ld;
    V a = xv[0] * W::load(c);
    #pragma GCC unroll 16
    for (int v = 1; v < NB; ++v) a += xv[v] * W::load(c + v * k);
    y[j] = W::sum(a);
  }
}
}  // namespace detail

/// y = M' x  (y has cols entries).
template <typename S>
inline void mat_t_vec_ld(const S* M, int ld, int rows, int cols, const S* x, S* y) {
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    constexpr int k = W::kWidth;
    const int nv = rows / k;
    if (nv >= 1 && nv <= 16 && rows == nv * k) {
      // Common case (n a multiple of the width, up to 16 vectors): x stays in registers.
      switch (nv) {
        case 1: detail::gemv_t_block<S, 1>(M, ld, cols, x, y); return;
        case 2: detail::gemv_t_block<S, 2>(M, ld, cols, x, y); return;
        case 3: detail::gemv_t_block<S, 3>(M, ld, cols, x, y); return;
        case 4: detail::gemv_t_block<S, 4>(M, ld, cols, x, y); return;
        case 5: detail::gemv_t_block<S, 5>(M, ld, cols, x, y); return;
        case 6: detail::gemv_t_block<S, 6>(M, ld, cols, x, y); return;
        case 7: detail::gemv_t_block<S, 7>(M, ld, cols, x, y); return;
        case 8: detail::gemv_t_block<S, 8>(M, ld, cols, x, y); return;
        case 9: detail::gemv_t_block<S, 9>(M, ld, cols, x, y); return;
        case 10: detail::gemv_t_block<S, 10>(M, ld, cols, x, y); return;
        case 11: detail::gemv_t_block<S, 11>(M, ld, cols, x, y); return;
        case 12: detail::gemv_t_block<S, 12>(M, ld, cols, x, y); return;
        default: break;
      }
    }
    int j = 0;
    for (; j + 4 <= cols; j += 4) {
      const S* c0 = M + j * ld;
      const S* c1 = c0 + ld;
      const S* c2 = c1 + ld;
      const S* c3 = c2 + ld;
      S t0 = S(0), t1 = S(0), t2 = S(0), t3 = S(0);
      int i = 0;
      if (rows >= k) {
        const typename W::V x0 = W::load(x);
        typename W::V a0 = W::load(c0) * x0, a1 = W::load(c1) * x0, a2 = W::load(c2) * x0, a3 = W::load(c3) * x0;
        for (i = k; i + k <= rows; i += k) {
          const typename W::V xi = W::load(x + i);
          a0 += W::load(c0 + i) * xi;
          a1 += W::load(c1 + i) * xi;
          a2 += W::load(c2 + i) * xi;
          a3 += W::load(c3 + i) * xi;
        }
        t0 = W::sum(a0); t1 = W::sum(a1); t2 = W::sum(a2); t3 = W::sum(a3);
      }
      for (; i < rows; ++i) {
        t0 += c0[i] * x[i]; t1 += c1[i] * x[i]; t2 += c2[i] * x[i]; t3 += c3[i] * x[i];
      }
      y[j] = t0; y[j + 1] = t1; y[j + 2] = t2; y[j + 3] = t3;
    }
    for (; j < cols; ++j) y[j] = dot(M + j * ld, x, rows);
  } else {
    for (int j = 0; j < cols; ++j) y[j] = dot(M + j * ld, x, rows);
  }
}

/// y -= M x  (y has rows entries).
template <typename S>
inline void mat_vec_sub_ld(const S* M, int ld, int rows, int cols, const S* x, S* y) {
  if constexpr (use_simd<S>()) {
    detail::gemv_n<S, true, true>(M, ld, rows, cols, x, y);
  } else {
    for (int j = 0; j < cols; ++j) axpy(-x[j], M + j * ld, y, rows);
  }
}

/// y = M x  (y has rows entries).
template <typename S>
inline void mat_vec_ld(const S* M, int ld, int rows, int cols, const S* x, S* y) {
  if constexpr (use_simd<S>()) {
    detail::gemv_n<S, false, false>(M, ld, rows, cols, x, y);
  } else {
    fill(S(0), y, rows);
    for (int j = 0; j < cols; ++j) axpy(x[j], M + j * ld, y, rows);
  }
}

/// y = M' x for a block with leading dimension = rows.
template <typename S>
inline void mat_t_vec(const S* M, int rows, int cols, const S* x, S* y) {
  mat_t_vec_ld(M, rows, rows, cols, x, y);
}

/// y = M x for a block with leading dimension = rows.
template <typename S>
inline void mat_vec(const S* M, int rows, int cols, const S* x, S* y) {
  mat_vec_ld(M, rows, rows, cols, x, y);
}

namespace detail {
/// M(block, 0:cols) -= w(block) v' with w held in NB registers.
template <typename S, int NB>
COCARRY_QP_INLINE void rank1_sub_block(S* M, int ld, int cols, const S* w, const S* v) {
  using W = Simd<S>;
  using V = typename W::V;
  constexpr int k = W::kWidth;
  V wv[NB];
#pragma GCC unroll 16
  for (int b = 0; b < NB; ++b) wv[b] = W::load(w + b * k);
  for (int j = 0; j < cols; ++j) {
    const V vj = W::splat(v[j]);
    S* c = M + j * ld;
#pragma GCC unroll 16
    for (int b = 0; b < NB; ++b) W::store(c + b * k, W::load(c + b * k) - vj * wv[b]);
  }
}
}  // namespace detail

/// M -= w v'  (M rows x cols with leading dimension = rows).
template <typename S>
inline void rank1_sub(S* M, int rows, int cols, const S* w, const S* v) {
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    constexpr int k = W::kWidth;
    int i = 0;
    for (; i + detail::kMaxBlock * k <= rows; i += detail::kMaxBlock * k)
      detail::rank1_sub_block<S, detail::kMaxBlock>(M + i, rows, cols, w + i, v);
    switch ((rows - i) / k) {
      case 1: detail::rank1_sub_block<S, 1>(M + i, rows, cols, w + i, v); break;
      case 2: detail::rank1_sub_block<S, 2>(M + i, rows, cols, w + i, v); break;
      case 3: detail::rank1_sub_block<S, 3>(M + i, rows, cols, w + i, v); break;
      case 4: detail::rank1_sub_block<S, 4>(M + i, rows, cols, w + i, v); break;
      case 5: detail::rank1_sub_block<S, 5>(M + i, rows, cols, w + i, v); break;
      case 6: detail::rank1_sub_block<S, 6>(M + i, rows, cols, w + i, v); break;
      case 7: detail::rank1_sub_block<S, 7>(M + i, rows, cols, w + i, v); break;
      default: break;
    }
    i += ((rows - i) / k) * k;
    for (; i < rows; ++i)
      for (int j = 0; j < cols; ++j) M[j * rows + i] -= w[i] * v[j];
  } else {
    for (int j = 0; j < cols; ++j) axpy(-v[j], w, M + j * rows, rows);
  }
}

namespace detail {
/// rank1_sub_block fused with y_j = M(:, j)' c on the updated columns (rows = NB vectors).
template <typename S, int NB>
COCARRY_QP_INLINE void rank1_sub_dot_block(S* M, int ld, int cols, const S* w, const S* v, const S* c, S* y) {
  using W = Simd<S>;
  using V = typename W::V;
  constexpr int k = W::kWidth;
  V wv[NB];
#pragma GCC unroll 16
  for (int b = 0; b < NB; ++b) wv[b] = W::load(w + b * k);
  for (int j = 0; j < cols; ++j) {
    const V vj = W::splat(v[j]);
    S* col = M + j * ld;
    V m0 = W::load(col) - vj * wv[0];
    W::store(col, m0);
    V a = W::load(c) * m0;
#pragma GCC unroll 16
    for (int b = 1; b < NB; ++b) {
      const V mb = W::load(col + b * k) - vj * wv[b];
      W::store(col + b * k, mb);
      a += W::load(c + b * k) * mb;
    }
    y[j] = W::sum(a);
  }
}
}  // namespace detail

/// M -= w v' and then y = M' c (M rows x cols, leading dimension = rows): one pass over M.
template <typename S>
inline void rank1_sub_dot(S* M, int rows, int cols, const S* w, const S* v, const S* c, S* y) {
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    constexpr int k = W::kWidth;
    const int nv = rows / k;
    if (rows == nv * k) {
      switch (nv) {
        case 1: detail::rank1_sub_dot_block<S, 1>(M, rows, cols, w, v, c, y); return;
        case 2: detail::rank1_sub_dot_block<S, 2>(M, rows, cols, w, v, c, y); return;
        case 3: detail::rank1_sub_dot_block<S, 3>(M, rows, cols, w, v, c, y); return;
        case 4: detail::rank1_sub_dot_block<S, 4>(M, rows, cols, w, v, c, y); return;
        case 5: detail::rank1_sub_dot_block<S, 5>(M, rows, cols, w, v, c, y); return;
        case 6: detail::rank1_sub_dot_block<S, 6>(M, rows, cols, w, v, c, y); return;
        case 7: detail::rank1_sub_dot_block<S, 7>(M, rows, cols, w, v, c, y); return;
        case 8: detail::rank1_sub_dot_block<S, 8>(M, rows, cols, w, v, c, y); return;
        case 9: detail::rank1_sub_dot_block<S, 9>(M, rows, cols, w, v, c, y); return;
        case 10: detail::rank1_sub_dot_block<S, 10>(M, rows, cols, w, v, c, y); return;
        case 11: detail::rank1_sub_dot_block<S, 11>(M, rows, cols, w, v, c, y); return;
        case 12: detail::rank1_sub_dot_block<S, 12>(M, rows, cols, w, v, c, y); return;
        default: break;
      }
    }
  }
  rank1_sub(M, rows, cols, w, v);
  mat_t_vec(M, rows, cols, c, y);
}

/// Most violated side among `count` candidates: v_i = max(mlo_i (lo_i - s_i), mhi_i (s_i - hi_i))
/// with masks mlo, mhi in {0, 1} (an absent or active side has mask 0, so no infinite bound is
/// ever needed). Returns the first index of the largest v_i if it exceeds `threshold`, else -1;
/// *side = 0 when the lower side is the violated one. `v` is scratch of `count` entries.
template <typename S>
inline int most_violated(const S* lo, const S* hi, const S* mlo, const S* mhi, const S* s, S* v, int count,
                         S threshold, int* side, S* worst) {
  if (count == 0) return -1;
  (void)v;
  int i = 0;
  S top = threshold;
  int best = -1;
  if constexpr (use_simd<S>()) {
    // One vectorised pass: per lane the largest v_i (first one on ties) and its index, then
    // the lanes are merged (largest value, smallest index on ties: the first index overall).
    using W = Simd<S>;
    using V = typename W::V;
    constexpr int k = W::kWidth;
    if (count >= k) {
      V vmax = W::splat(threshold);
      V vidx = W::splat(S(-1));
      V cur;
      for (int l = 0; l < k; ++l) cur[l] = static_cast<S>(l);
      const V step = W::splat(static_cast<S>(k));
      for (; i + k <= count; i += k) {
        const V si = W::load(s + i);
        const V vl = W::load(mlo + i) * (W::load(lo + i) - si);
        const V vu = W::load(mhi + i) * (si - W::load(hi + i));
        const V vi = vl > vu ? vl : vu;
        const auto better = vi > vmax;
        vmax = better ? vi : vmax;
        vidx = better ? cur : vidx;
        cur += step;
      }
      S best_idx = S(-1);
      for (int l = 0; l < k; ++l) {
        if (vidx[l] < S(0)) continue;
        if (vmax[l] > top || (vmax[l] == top && best_idx >= S(0) && vidx[l] < best_idx)) {
          top = vmax[l];
          best_idx = vidx[l];
        }
      }
      if (best_idx >= S(0)) best = static_cast<int>(best_idx);
    }
  }
  for (; i < count; ++i) {
    const S vl = mlo[i] * (lo[i] - s[i]);
    const S vu = mhi[i] * (s[i] - hi[i]);
    const S vi = vl > vu ? vl : vu;
    if (vi > top) { top = vi; best = i; }
  }
  if (best < 0) return -1;
  *side = mlo[best] * (lo[best] - s[best]) >= mhi[best] * (s[best] - hi[best]) ? 0 : 1;
  *worst = top;
  return best;
}

/// dst(c, r) = src(r, c) for a rows x cols block of a row-major src (leading dimension
/// src_ld) into a row-major dst (leading dimension dst_ld). SIMD: width x width tiles
/// transposed in registers by log2(width) butterfly stages of lane shuffles.
template <typename S>
inline void transpose(const S* src, int src_ld, int rows, int cols, S* dst, int dst_ld) {
  int r0 = 0;
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    using V = typename W::V;
    constexpr int k = W::kWidth;
    using I = std::conditional_t<sizeof(S) == 8, long long, int>;
    typedef I Mask __attribute__((vector_size(sizeof(V))));
    for (; r0 + k <= rows; r0 += k) {
      int c0 = 0;
      for (; c0 + k <= cols; c0 += k) {
        V t[k];
#pragma GCC unroll 16
        for (int r = 0; r < k; ++r) t[r] = W::load(src + (r0 + r) * src_ld + c0);
#pragma GCC unroll 8
        for (int b = k / 2; b >= 1; b /= 2) {
          Mask lo{}, hi{};
          for (int l = 0; l < k; ++l) {
            lo[l] = static_cast<I>((l & b) == 0 ? l : k + l - b);
            hi[l] = static_cast<I>((l & b) == 0 ? l + b : k + l);
          }
#pragma GCC unroll 16
          for (int r = 0; r < k; ++r) {
            if ((r & b) != 0) continue;
            const V a = t[r];
            t[r] = __builtin_shuffle(a, t[r + b], lo);
            t[r + b] = __builtin_shuffle(a, t[r + b], hi);
          }
        }
#pragma GCC unroll 16
        for (int c = 0; c < k; ++c) W::store(dst + (c0 + c) * dst_ld + r0, t[c]);
      }
      for (int r = r0; r < r0 + k; ++r)
        for (int c = c0; c < cols; ++c) dst[c * dst_ld + r] = src[r * src_ld + c];
    }
  }
  for (int r = r0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) dst[c * dst_ld + r] = src[r * src_ld + c];
}

/// Plane rotation of two vectors: (a, b) <- (c a + s b, -s a + c b).
template <typename S>
inline void rotate(S c, S s, S* a, S* b, int n) {
  int i = 0;
  if constexpr (use_simd<S>()) {
    using W = Simd<S>;
    const typename W::V vc = W::splat(c);
    const typename W::V vs = W::splat(s);
    for (; i + W::kWidth <= n; i += W::kWidth) {
      const typename W::V ai = W::load(a + i);
      const typename W::V bi = W::load(b + i);
      W::store(a + i, vc * ai + vs * bi);
      W::store(b + i, vc * bi - vs * ai);
    }
  }
  for (; i < n; ++i) {
    const S ai = a[i];
    const S bi = b[i];
    a[i] = c * ai + s * bi;
    b[i] = c * bi - s * ai;
  }
}

}  // namespace cocarry::qp::kernels
