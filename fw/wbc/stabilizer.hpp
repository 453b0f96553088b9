#pragma once
// Closed-loop balance stabilizer in front of the whole-body QP (the spec relied on HRP-4's own
// stabilizer, Sect. 5, and names a dedicated one as future work, Sect. 6).
//
// DCM feedback on the LIPM (omega = sqrt(g / c_z)): xi = c + cdot / omega obeys
// xi_dot = omega (xi - z). Commanding z_des = z_ref + (1 + k_xi / omega) e_xi, e_xi = xi - xi_ref,
// gives e_xi_dot = -k_xi e_xi (exponential DCM convergence). An optional proportional term on the
// measured ZMP, k_z (z_des - z_meas), compensates the lag of the realised ZMP. The ZMP correction
// dz = z_des - z_ref (saturated) is realised through the CoM reference the QP tracks: the offset
// dc is itself a LIPM driven by dz, dcdd = omega^2 (dc - dz), so a robot that tracks c_ref + dc
// realises the ZMP z_ref + dz exactly and the closed loop on the DCM error is e_dot = -k_xi e
// (optional leak to zero with a time constant; saturated). The measured base attitude gives a
// torso orientation correction -k_att (tilt_meas - tilt_model) (roll/pitch), saturated.
// Foot references: the stance feet are contact constraints of the QP (eq. 43) and are not moved;
// the swing foot's landing point is shifted by k_step e_xi (DCM step adjustment: the foot lands
// where the perturbed DCM has gone), faded in over the swing phase, saturated.
//
// Switchable (Settings::enabled): off, the references pass through unchanged and the offset
// state is reset.
#include <Eigen/Core>

#include "fw/core/status.hpp"
#include "fw/core/time.hpp"

namespace cocarry::wbc {

template <typename S>
struct StabilizerSettings {
  bool enabled = true;
  S dcm_gain = S(3);               ///< [1/s] k_xi: DCM error convergence rate
  S zmp_gain = S(0);               ///< [-] k_z: measured-ZMP error feedback (0: off)
  S max_zmp_correction = S(0.04);  ///< [m] per axis saturation of dz
  S max_com_offset = S(0.03);      ///< [m] per axis saturation of the CoM reference offset
  S offset_leak_time = S(0);       ///< [s] time constant of the offset's return to zero (0: no leak)
  S step_gain = S(0);              ///< [-] k_step: swing landing shift per m of DCM error (0: off)
  S max_step_adjustment = S(0.05); ///< [m] per axis saturation of the swing-foot shift
  S attitude_gain = S(0.5);        ///< [-] k_att: torso correction per rad of measured tilt error
  S max_attitude_correction = S(0.1);  ///< [rad] per axis saturation
  S gravity = S(9.81);             ///< [m/s^2]
  S dt = core::control_period_seconds<S>();  ///< [s] tick
  [[nodiscard]] Status validate() const;
};

/// Pure DCM law: ZMP correction dz (x, y) for a DCM error, before saturation.
template <typename S>
Eigen::Matrix<S, 2, 1> dcm_zmp_correction(const Eigen::Matrix<S, 2, 1>& xi, const Eigen::Matrix<S, 2, 1>& xi_ref,
                                          S omega, S dcm_gain) {
  return (S(1) + dcm_gain / omega) * (xi - xi_ref);
}

/// Per-axis saturation to [-limit, limit].
template <typename S, int N>
Eigen::Matrix<S, N, 1> saturate(const Eigen::Matrix<S, N, 1>& x, S limit) {
  return x.cwiseMax(-limit).cwiseMin(limit);
}

template <typename S>
struct StabilizerInput {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  Vec3 com_ref = Vec3::Zero(), com_vel_ref = Vec3::Zero(), com_acc_ref = Vec3::Zero();  ///< WPG, world
  Eigen::Matrix<S, 2, 1> zmp_ref = Eigen::Matrix<S, 2, 1>::Zero();  ///< WPG ZMP, world
  Vec3 com = Vec3::Zero(), com_vel = Vec3::Zero();  ///< estimated (tilt-corrected) CoM state, world
  Eigen::Matrix<S, 2, 1> zmp_measured = Eigen::Matrix<S, 2, 1>::Zero();
  bool zmp_valid = false;                           ///< estim ZMP status ok this tick
  Eigen::Matrix<S, 2, 1> tilt_measured = Eigen::Matrix<S, 2, 1>::Zero();  ///< IMU roll, pitch [rad]
  Eigen::Matrix<S, 2, 1> tilt_model = Eigen::Matrix<S, 2, 1>::Zero();     ///< model base roll, pitch
  bool attitude_valid = false;
  bool swing_active = false;        ///< single support: a swing foot exists
  S swing_phase = S(0);             ///< [0, 1] elapsed fraction of the swing
};

template <typename S>
struct StabilizerOutput {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  Vec3 com_ref = Vec3::Zero(), com_vel_ref = Vec3::Zero(), com_acc_ref = Vec3::Zero();  ///< corrected
  Eigen::Matrix<S, 2, 1> zmp_correction = Eigen::Matrix<S, 2, 1>::Zero();  ///< dz after saturation
  Eigen::Matrix<S, 2, 1> dcm_error = Eigen::Matrix<S, 2, 1>::Zero();
  Eigen::Matrix<S, 2, 1> torso_correction = Eigen::Matrix<S, 2, 1>::Zero();  ///< roll, pitch [rad]
  Eigen::Matrix<S, 2, 1> swing_correction = Eigen::Matrix<S, 2, 1>::Zero();  ///< [m] add to the swing sole x, y
  Eigen::Matrix<S, 2, 1> swing_correction_vel = Eigen::Matrix<S, 2, 1>::Zero();  ///< [m/s] its rate
  bool saturated = false;
  Status status = Status::kNotReady;  ///< kOk; kInvalidInput: non-finite input, references passed through
};

template <typename S>
class Stabilizer {
 public:
  [[nodiscard]] Status configure(const StabilizerSettings<S>& settings);
  void reset();
  /// New gains at run time: validated like configure() (kInvalidInput, or kNotReady before
  /// configure(): nothing changes), the state (offset, its rate) kept so that the corrected reference does not jump.
  [[nodiscard]] Status retune(const StabilizerSettings<S>& settings);
  const StabilizerOutput<S>& update(const StabilizerInput<S>& in);
  const StabilizerOutput<S>& output() const { return out_; }
  const StabilizerSettings<S>& settings() const { return settings_; }

 private:
  StabilizerSettings<S> settings_{};
  bool configured_ = false;
  Eigen::Matrix<S, 2, 1> offset_ = Eigen::Matrix<S, 2, 1>::Zero();      ///< dc
  Eigen::Matrix<S, 2, 1> offset_vel_ = Eigen::Matrix<S, 2, 1>::Zero();  ///< dcdot
  Eigen::Matrix<S, 2, 1> last_swing_ = Eigen::Matrix<S, 2, 1>::Zero();  ///< previous swing correction
  StabilizerOutput<S> out_{};
};

extern template class Stabilizer<double>;
extern template class Stabilizer<float>;
extern template struct StabilizerSettings<double>;
extern template struct StabilizerSettings<float>;

}  // namespace cocarry::wbc
