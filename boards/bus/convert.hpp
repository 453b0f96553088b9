#pragma once
// Model units -> bus integers without undefined behaviour: every value is checked finite and
// inside the integer's range BEFORE the cast (a float->int cast out of range is UB).
#include <cmath>
#include <cstdint>

#include "boards/bus/spec.hpp"

namespace cocarry::bus {

/// Round x / lsb to the nearest integer in [lo, hi]; false (out untouched) if not representable.
inline bool to_fixed(double x, double lsb, double lo, double hi, double& rounded) {
  if (!std::isfinite(x) || !(lsb > 0.0)) return false;
  const double r = std::nearbyint(x / lsb);
  if (!(r >= lo && r <= hi)) return false;
  rounded = r;
  return true;
}
inline bool to_i16(double x, double lsb, std::int16_t& out) {
  double r = 0.0;
  if (!to_fixed(x, lsb, -32768.0, 32767.0, r)) return false;
  out = static_cast<std::int16_t>(r);
  return true;
}
inline bool to_u16(double x, double lsb, std::uint16_t& out) {
  double r = 0.0;
  if (!to_fixed(x, lsb, 0.0, 65535.0, r)) return false;
  out = static_cast<std::uint16_t>(r);
  return true;
}
inline bool to_i32(double x, double lsb, std::int32_t& out) {
  double r = 0.0;
  if (!to_fixed(x, lsb, -2147483648.0, 2147483647.0, r)) return false;
  out = static_cast<std::int32_t>(r);
  return true;
}

/// As to_i16 but saturating at the int16 range (a sensor's reading clips); false only for NaN.
inline bool to_i16_saturating(double x, double lsb, std::int16_t& out) {
  if (std::isnan(x) || !(lsb > 0.0)) return false;
  const double r = x / lsb;
  out = r >= 32767.0 ? std::int16_t{32767} : r <= -32768.0 ? std::int16_t{-32768}
                                                            : static_cast<std::int16_t>(std::nearbyint(r));
  return true;
}

/// counts = offset + direction q counts_per_rad (rounded); false if not representable.
inline bool rad_to_counts(const JointSpec& j, double q, std::int32_t& out) {
  if (!std::isfinite(q)) return false;
  const double c = static_cast<double>(j.offset_counts) + static_cast<double>(j.direction) * q * counts_per_rad(j);
  return to_i32(c, 1.0, out);
}
/// [rad/s] -> [counts/s].
inline bool rad_s_to_counts(const JointSpec& j, double qdot, std::int32_t& out) {
  if (!std::isfinite(qdot)) return false;
  return to_i32(static_cast<double>(j.direction) * qdot * counts_per_rad(j), 1.0, out);
}

constexpr double kTorqueLsb = 0.01;       ///< command tau_ff [Nm/count]
constexpr double kKpLsb = 0.1;            ///< [Nm/rad per count]
constexpr double kKdLsb = 0.01;           ///< [Nm s/rad per count]
constexpr double kCurrentLsb = 0.001;     ///< [A/count]
constexpr double kTemperatureLsb = 0.1;   ///< [degC/count]

}  // namespace cocarry::bus
