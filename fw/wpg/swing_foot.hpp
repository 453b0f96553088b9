#pragma once
// Swing foot trajectory (Sect. 3.3): cubic in x, y (eq. 23), two cubics in z with the apex
// r_sth at t_swf / 2 (eq. 24). Time restarts at lift-off.
#include <Eigen/Core>

namespace cocarry::wpg {

/// Position, velocity, acceleration of one scalar polynomial at one instant.
template <typename S>
struct Pva {
  S p;
  S v;
  S a;
};

/// eq. 23 for one axis: rest-to-rest cubic from r0 (lift-off) to rf (landing) over t_swf.
template <typename S>
Pva<S> swing_xy_eq23(S r0, S rf, S t_swf, S t) {
  const S d = rf - r0;
  const S c2 = S(3) * d / (t_swf * t_swf);
  const S c3 = -S(2) * d / (t_swf * t_swf * t_swf);
  return {r0 + c2 * t * t + c3 * t * t * t, S(2) * c2 * t + S(3) * c3 * t * t, S(2) * c2 + S(6) * c3 * t};
}

/// eq. 24: height with r(0) = r(t_swf) = 0, zero velocity at both ends and r(t_swf/2) = r_sth.
template <typename S>
Pva<S> swing_z_eq24(S r_sth, S t_swf, S t) {
  const S a = S(12) * r_sth / (t_swf * t_swf);
  const S b = S(16) * r_sth / (t_swf * t_swf * t_swf);
  const S half = t_swf / S(2);
  if (t <= half) return {a * t * t - b * t * t * t, S(2) * a * t - S(3) * b * t * t, S(2) * a - S(6) * b * t};
  const S s = t - half;
  return {r_sth - a * s * s + b * s * s * s, -S(2) * a * s + S(3) * b * s * s, -S(2) * a + S(6) * b * s};
}

/// Cubic from (p_s, v_s) at t_s to (p_f, 0) at t_swf. The landing target may move while the foot
/// swings (the MPC re-optimises it every 100 ms): re-fitting from the current state keeps the
/// reference continuous, and with an unchanged target it reproduces eq. 23 exactly.
template <typename S>
struct SwingCubic {
  S t_s{0};
  S p_s{0};
  S v_s{0};
  S p_f{0};
  S t_f{1};

  static SwingCubic from_rest(S r0, S rf, S t_swf) { return {S(0), r0, S(0), rf, t_swf}; }

  /// Re-target at time t from the current point of this cubic.
  SwingCubic retarget(S t, S new_pf) const {
    const Pva<S> now = eval(t);
    return {t, now.p, now.v, new_pf, t_f};
  }

  Pva<S> eval(S t) const {
    const S D = t_f - t_s;
    if (!(D > S(0))) return {p_f, S(0), S(0)};
    if (t >= t_f) return {p_f, S(0), S(0)};
    const S s = t < t_s ? S(0) : t - t_s;
    const S d = p_f - p_s;
    const S c2 = (S(3) * d - S(2) * v_s * D) / (D * D);
    const S c3 = (-S(2) * d + v_s * D) / (D * D * D);
    return {p_s + v_s * s + c2 * s * s + c3 * s * s * s, v_s + S(2) * c2 * s + S(3) * c3 * s * s,
            S(2) * c2 + S(6) * c3 * s};
  }
};

}  // namespace cocarry::wpg
