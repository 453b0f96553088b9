#pragma once
// Unsigned 128-bit helpers for the 64-bit fixed-point scalar. The portable versions use only
// 32/64-bit operations (Cortex-R5 has no __int128); the host uses the compiler's 128-bit type.
// Both paths are compiled on the host so a test can check one against the other.
#include <cstdint>

namespace cocarry::core::detail {

struct U128 {
  std::uint64_t hi;
  std::uint64_t lo;
};

/// 64 x 64 -> 128 by four 32 x 32 -> 64 partial products (schoolbook).
constexpr U128 mul_u64_portable(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t a_lo = a & 0xFFFFFFFFu, a_hi = a >> 32;
  const std::uint64_t b_lo = b & 0xFFFFFFFFu, b_hi = b >> 32;
  const std::uint64_t ll = a_lo * b_lo;
  const std::uint64_t lh = a_lo * b_hi;
  const std::uint64_t hl = a_hi * b_lo;
  const std::uint64_t hh = a_hi * b_hi;
  // Middle column: cannot overflow 64 bits (each term < 2^32).
  const std::uint64_t mid = (ll >> 32) + (lh & 0xFFFFFFFFu) + (hl & 0xFFFFFFFFu);
  return U128{hh + (lh >> 32) + (hl >> 32) + (mid >> 32), (mid << 32) | (ll & 0xFFFFFFFFu)};
}

constexpr bool less(U128 a, U128 b) { return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo); }
constexpr U128 sub(U128 a, U128 b) { return U128{a.hi - b.hi - (a.lo < b.lo ? 1u : 0u), a.lo - b.lo}; }
constexpr U128 shl1(U128 a) { return U128{(a.hi << 1) | (a.lo >> 63), a.lo << 1}; }

/// floor(n / d) for d != 0, when the quotient fits in 64 bits (n.hi < d): restoring division.
constexpr std::uint64_t div_u128_portable(U128 n, std::uint64_t d, std::uint64_t* remainder) {
  std::uint64_t rem = n.hi;  // < d by precondition
  std::uint64_t q = 0;
  for (int bit = 63; bit >= 0; --bit) {
    const bool carry = (rem >> 63) != 0;  // rem*2 would need 65 bits
    rem = (rem << 1) | ((n.lo >> bit) & 1u);
    q <<= 1;
    if (carry || rem >= d) {
      rem -= d;
      q |= 1u;
    }
  }
  if (remainder != nullptr) *remainder = rem;
  return q;
}

/// floor(sqrt(n)) of a 128-bit value (result < 2^64): digit-by-digit, two bits per step.
constexpr std::uint64_t isqrt_u128(U128 n) {
  U128 rem{0, 0};
  U128 root{0, 0};
  for (int i = 0; i < 64; ++i) {
    // bring down the next two bits of n
    rem = shl1(shl1(rem));
    rem.lo |= (n.hi >> 62) & 3u;
    n = shl1(shl1(n));
    root = shl1(root);
    const U128 trial = U128{(root.hi << 1) | (root.lo >> 63), (root.lo << 1) | 1u};  // 2*root + 1
    if (!less(rem, trial)) {
      rem = sub(rem, trial);
      root.lo |= 1u;
    }
  }
  return root.lo;
}

#if defined(__SIZEOF_INT128__)
#define COCARRY_HAVE_INT128 1
__extension__ typedef unsigned __int128 native_u128;
constexpr U128 mul_u64(std::uint64_t a, std::uint64_t b) {
  const native_u128 p = static_cast<native_u128>(a) * b;
  return U128{static_cast<std::uint64_t>(p >> 64), static_cast<std::uint64_t>(p)};
}
constexpr std::uint64_t div_u128(U128 n, std::uint64_t d, std::uint64_t* remainder) {
  const native_u128 num = (static_cast<native_u128>(n.hi) << 64) | n.lo;
  if (remainder != nullptr) *remainder = static_cast<std::uint64_t>(num % d);
  return static_cast<std::uint64_t>(num / d);
}
#else
#define COCARRY_HAVE_INT128 0
constexpr U128 mul_u64(std::uint64_t a, std::uint64_t b) { return mul_u64_portable(a, b); }
constexpr std::uint64_t div_u128(U128 n, std::uint64_t d, std::uint64_t* remainder) {
  return div_u128_portable(n, d, remainder);
}
#endif

}  // namespace cocarry::core::detail
