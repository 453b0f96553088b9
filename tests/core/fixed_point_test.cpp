// Fixed64 (Q32.32) against independent oracles: exact 128-bit integer formulas for the raw
// results, double arithmetic for values, and Eigen's double path for matrix code.
#include "fw/core/fixed_point.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <random>

#include "fw/core/fixed_matrix.hpp"
#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using cocarry::core::clear_fixed_flags;
using cocarry::core::Fixed64;
using cocarry::core::fixed_flag_raised;
using cocarry::core::fixed_flags;
using cocarry::core::FixedFlag;
namespace detail = cocarry::core::detail;

constexpr double kUlp = 1.0 / 4294967296.0;  // 2^-32

class FixedPoint : public ::testing::Test {
 protected:
  void SetUp() override { clear_fixed_flags(); }
};

TEST_F(FixedPoint, ConvertsExactValuesExactly) {
  EXPECT_EQ(Fixed64(3).raw(), std::int64_t{3} << 32);
  EXPECT_EQ(Fixed64(-2).raw(), -(std::int64_t{2} << 32));
  EXPECT_EQ(Fixed64(1.5).raw(), std::int64_t{3} << 31);
  EXPECT_EQ(Fixed64(-0.25f).raw(), -(std::int64_t{1} << 30));
  EXPECT_EQ(static_cast<double>(Fixed64(-1234.0625)), -1234.0625);
  EXPECT_EQ(Fixed64::from_raw(1), Fixed64::epsilon());
  EXPECT_EQ(fixed_flags(), 0u);
}

TEST_F(FixedPoint, RoundsDoubleToNearest) {
  // 0.1 is not representable: the error must be at most half an ulp.
  EXPECT_LE(std::abs(static_cast<double>(Fixed64(0.1)) - 0.1), 0.5 * kUlp);
  EXPECT_EQ(Fixed64(0.75 * kUlp).raw(), 1);
  EXPECT_EQ(Fixed64(0.25 * kUlp).raw(), 0);
  EXPECT_EQ(Fixed64(-0.75 * kUlp).raw(), -1);
}

TEST_F(FixedPoint, TruncatesToIntTowardZero) {
  EXPECT_EQ(Fixed64(2.75).to_int(), 2);
  EXPECT_EQ(Fixed64(-1.5).to_int(), -1);
  EXPECT_EQ(Fixed64(-3).to_int(), -3);
  EXPECT_EQ(Fixed64::lowest().to_int(), std::numeric_limits<std::int32_t>::min());
}

TEST_F(FixedPoint, ConversionOutOfRangeSaturatesAndFlags) {
  EXPECT_EQ(Fixed64(3e9), Fixed64::highest());
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kOverflow));
  clear_fixed_flags();
  EXPECT_EQ(Fixed64(-3e9), Fixed64::lowest());
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kOverflow));
  clear_fixed_flags();
  EXPECT_EQ(Fixed64(std::int64_t{1} << 40), Fixed64::highest());
  EXPECT_EQ(Fixed64(4000000000u), Fixed64::highest());
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kOverflow));
  clear_fixed_flags();
  EXPECT_EQ(Fixed64(2147483647).to_int(), 2147483647);  // largest exact integer
  EXPECT_EQ(Fixed64(-2147483647 - 1), Fixed64::lowest());
  EXPECT_EQ(fixed_flags(), 0u);
}

TEST_F(FixedPoint, NaNConvertsToZeroAndFlagsInvalid) {
  EXPECT_EQ(Fixed64(std::nan("")).raw(), 0);
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kInvalid));
  EXPECT_FALSE(fixed_flag_raised(FixedFlag::kOverflow));
  clear_fixed_flags();
  EXPECT_EQ(Fixed64(std::numeric_limits<double>::infinity()), Fixed64::highest());
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kOverflow));
}

TEST_F(FixedPoint, AddSubSaturateAndFlagsAreSticky) {
  EXPECT_EQ(Fixed64(1.25) + Fixed64(2.5), Fixed64(3.75));
  EXPECT_EQ(Fixed64(1.25) - Fixed64(2.5), Fixed64(-1.25));
  EXPECT_EQ(fixed_flags(), 0u);
  EXPECT_EQ(Fixed64(2000000000) + Fixed64(2000000000), Fixed64::highest());
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kOverflow));
  // sticky: an exact operation afterwards does not clear it
  EXPECT_EQ(Fixed64(1) + Fixed64(1), Fixed64(2));
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kOverflow));
  clear_fixed_flags();
  EXPECT_EQ(Fixed64(-2000000000) - Fixed64(2000000000), Fixed64::lowest());
  EXPECT_EQ(Fixed64(2000000000) - Fixed64(-2000000000), Fixed64::highest());
  EXPECT_EQ(-Fixed64::lowest(), Fixed64::highest());
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kOverflow));
  clear_fixed_flags();
  EXPECT_EQ(fixed_flags(), 0u);
}

// Exact oracle: round-half-away-from-zero of a*b / 2^32 computed directly in 128-bit signed math.
__extension__ typedef __int128 i128;
i128 round_div_pow32(i128 v) {
  const i128 half = i128{1} << 31;
  return v >= 0 ? (v + half) >> 32 : -((-v + half) >> 32);
}
i128 clamp64(i128 v) {
  const i128 hi = std::numeric_limits<std::int64_t>::max();
  const i128 lo = std::numeric_limits<std::int64_t>::min();
  return v > hi ? hi : (v < lo ? lo : v);
}

TEST_F(FixedPoint, MultiplyMatchesExactOracle) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 20000; ++i) {
    // mix magnitudes so both in-range and saturating products occur
    const int shift_a = static_cast<int>(rng() % 63), shift_b = static_cast<int>(rng() % 63);
    const std::int64_t a = static_cast<std::int64_t>(rng()) >> shift_a;
    const std::int64_t b = static_cast<std::int64_t>(rng()) >> shift_b;
    const i128 exact = round_div_pow32(static_cast<i128>(a) * b);
    const i128 expected = clamp64(exact);
    clear_fixed_flags();
    const Fixed64 got = Fixed64::from_raw(a) * Fixed64::from_raw(b);
    ASSERT_EQ(static_cast<i128>(got.raw()), expected) << a << " * " << b;
    ASSERT_EQ(fixed_flag_raised(FixedFlag::kOverflow), exact != expected) << a << " * " << b;
  }
}

TEST_F(FixedPoint, MultiplyAgreesWithDouble) {
  EXPECT_EQ(Fixed64(1.5) * Fixed64(-2.25), Fixed64(-3.375));
  EXPECT_NEAR(static_cast<double>(Fixed64(3.14159) * Fixed64(2.71828)), 3.14159 * 2.71828, 4 * kUlp);
  EXPECT_EQ(Fixed64(70000) * Fixed64(70000), Fixed64::highest());
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kOverflow));
}

TEST_F(FixedPoint, DivideMatchesExactOracle) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 20000; ++i) {
    const int shift_a = static_cast<int>(rng() % 63), shift_b = static_cast<int>(rng() % 63);
    const std::int64_t a = static_cast<std::int64_t>(rng()) >> shift_a;
    const std::int64_t b = static_cast<std::int64_t>(rng()) >> shift_b;
    if (b == 0) continue;
    const i128 num = static_cast<i128>(a) * (i128{1} << 32);
    // round half away from zero: q = (2|num| + |b|) / (2|b|)
    const i128 an = num < 0 ? -num : num, ab = b < 0 ? -static_cast<i128>(b) : b;
    const i128 mag = (2 * an + ab) / (2 * ab);
    const i128 exact = ((num < 0) != (b < 0)) ? -mag : mag;
    const i128 expected = clamp64(exact);
    clear_fixed_flags();
    const Fixed64 got = Fixed64::from_raw(a) / Fixed64::from_raw(b);
    ASSERT_EQ(static_cast<i128>(got.raw()), expected) << a << " / " << b;
    ASSERT_EQ(fixed_flag_raised(FixedFlag::kOverflow), exact != expected) << a << " / " << b;
  }
}

TEST_F(FixedPoint, DivideByZeroIsDefinedAndFlagged) {
  EXPECT_EQ(Fixed64(5) / Fixed64(0), Fixed64::highest());
  EXPECT_EQ(Fixed64(-5) / Fixed64(0), Fixed64::lowest());
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kDivByZero));
  EXPECT_FALSE(fixed_flag_raised(FixedFlag::kOverflow));
  clear_fixed_flags();
  EXPECT_EQ(Fixed64(0) / Fixed64(0), Fixed64(0));
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kDivByZero));
  clear_fixed_flags();
  EXPECT_NEAR(static_cast<double>(Fixed64(1) / Fixed64(3)), 1.0 / 3.0, kUlp);
  EXPECT_EQ(Fixed64(1) / Fixed64::epsilon(), Fixed64::highest());  // 2^32 does not fit
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kOverflow));
}

TEST_F(FixedPoint, SqrtIsFloorOfExactRoot) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 5000; ++i) {
    const std::int64_t x = static_cast<std::int64_t>(rng() >> (1 + rng() % 63));
    const Fixed64 r = sqrt(Fixed64::from_raw(x));
    // floor property on the raw scale: r^2 <= x * 2^32 < (r + 1)^2
    const i128 target = static_cast<i128>(x) << 32;
    const i128 rr = r.raw();
    ASSERT_LE(rr * rr, target) << x;
    ASSERT_GT((rr + 1) * (rr + 1), target) << x;
  }
  EXPECT_EQ(sqrt(Fixed64(4)), Fixed64(2));
  EXPECT_EQ(sqrt(Fixed64(0.25)), Fixed64(0.5));
  EXPECT_NEAR(static_cast<double>(sqrt(Fixed64(2))), std::sqrt(2.0), kUlp);
  EXPECT_EQ(fixed_flags(), 0u);
  EXPECT_EQ(sqrt(Fixed64(-1)), Fixed64(0));
  EXPECT_TRUE(fixed_flag_raised(FixedFlag::kInvalid));
}

TEST_F(FixedPoint, AbsMinMaxComparisonsAndClassification) {
  EXPECT_EQ(abs(Fixed64(-2.5)), Fixed64(2.5));
  EXPECT_EQ(min(Fixed64(-1), Fixed64(2)), Fixed64(-1));
  EXPECT_EQ(max(Fixed64(-1), Fixed64(2)), Fixed64(2));
  EXPECT_LT(Fixed64(-1), Fixed64(0.5));
  EXPECT_GE(Fixed64(1), Fixed64(1));
  EXPECT_NE(Fixed64(1), Fixed64::from_raw((std::int64_t{1} << 32) + 1));
  EXPECT_TRUE(isfinite(Fixed64(12345)));
  EXPECT_FALSE(isfinite(Fixed64::highest()));
  EXPECT_TRUE(isinf(Fixed64::lowest()));
  EXPECT_FALSE(isnan(Fixed64::highest()));
  EXPECT_EQ(abs(Fixed64::lowest()), Fixed64::highest());
}

TEST(WideInt, PortablePathMatchesNativeOnRandomAndEdgeValues) {
  std::mt19937_64 rng(4);
  const std::uint64_t edges[] = {0u, 1u, 0xFFFFFFFFu, 0x100000000u, ~std::uint64_t{0}, std::uint64_t{1} << 63};
  auto check = [](std::uint64_t a, std::uint64_t b) {
    const detail::U128 p = detail::mul_u64_portable(a, b);
    const unsigned __int128 n = static_cast<unsigned __int128>(a) * b;
    ASSERT_EQ(p.hi, static_cast<std::uint64_t>(n >> 64));
    ASSERT_EQ(p.lo, static_cast<std::uint64_t>(n));
    if (b != 0 && (a >> 32) < b) {
      const detail::U128 num{a >> 32, a << 32};
      std::uint64_t rem = 0;
      const std::uint64_t q = detail::div_u128_portable(num, b, &rem);
      const unsigned __int128 nn = (static_cast<unsigned __int128>(num.hi) << 64) | num.lo;
      ASSERT_EQ(q, static_cast<std::uint64_t>(nn / b));
      ASSERT_EQ(rem, static_cast<std::uint64_t>(nn % b));
    }
  };
  for (std::uint64_t a : edges)
    for (std::uint64_t b : edges) check(a, b);
  for (int i = 0; i < 20000; ++i) check(rng() >> (rng() % 64), rng() >> (rng() % 64));
  EXPECT_EQ(detail::isqrt_u128(detail::U128{~std::uint64_t{0}, ~std::uint64_t{0}}), ~std::uint64_t{0});
}

// ---------------------------------------------------------------- as an Eigen scalar
using Mat3 = Eigen::Matrix<Fixed64, 3, 3>;
using Vec3 = Eigen::Matrix<Fixed64, 3, 1>;

TEST_F(FixedPoint, EigenProductsMatchDouble) {
  Eigen::Matrix3d ad;
  ad << 1.5, -0.25, 2.0, 0.125, 3.0, -1.0, 0.5, 0.75, -2.5;
  Eigen::Vector3d xd(0.3, -1.2, 2.2);
  const Mat3 a = ad.cast<Fixed64>();
  const Vec3 x = xd.cast<Fixed64>();
  Vec3 y;
  COCARRY_EXPECT_NO_ALLOC(y.noalias() = a * x);
  EXPECT_LT((y.cast<double>() - ad * xd).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_NEAR(static_cast<double>(x.norm()), xd.norm(), 1e-8);
  EXPECT_NEAR(static_cast<double>(a.trace()), ad.trace(), 1e-12);
  EXPECT_TRUE(cocarry::core::all_finite(a));
  Mat3 b = a;
  b(1, 2) = Fixed64::highest();  // saturated = infinite
  EXPECT_FALSE(cocarry::core::all_finite(b));
  EXPECT_EQ(fixed_flags(), 0u);
}

TEST_F(FixedPoint, EigenCholeskySolveMatchesDouble) {
  Eigen::Matrix3d md;
  md << 4.0, 1.0, 0.5, 1.0, 3.0, 0.25, 0.5, 0.25, 2.0;  // SPD
  const Eigen::Vector3d bd(1.0, -2.0, 0.5);
  const Eigen::Vector3d xd = md.llt().solve(bd);
  const Mat3 m = md.cast<Fixed64>();
  Eigen::LLT<Mat3> llt(m);
  ASSERT_EQ(llt.info(), Eigen::Success);
  const Vec3 x = llt.solve(bd.cast<Fixed64>());
  EXPECT_LT((x.cast<double>() - xd).cwiseAbs().maxCoeff(), 1e-8);
  // and the residual of the fixed-point solution in double
  EXPECT_LT((md * x.cast<double>() - bd).norm(), 1e-8);
  EXPECT_EQ(fixed_flags(), 0u);
}

}  // namespace
