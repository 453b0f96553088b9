#pragma once
// Assembly of the MPC QPs of Sect. 3.2 into the solver's static storage:
//   min  w1 ||tracking||^2 + w2 ||u~||^2 + w3 ||z~||^2 (+ w4 ||f~||^2) + w_r ||r~ - r_nom||^2
//   s.t. z_lo - s_z <= S_z x <= z_hi - s_z   (eq. 14, local support-foot frames)
//        r_lo <= r~ <= r_hi                  (eq. 16; footsteps outside the horizon: lo = hi)
//        f_lo <= f~ <= f_hi                  (eq. 22, leader with the wrench in x)
// tracking: standard  c_dot - v_ref                                  (velocity tracking)
//           stop      c_dot                                          (recovery plan, any mode)
//           leader    (c_ddot_ref - c_ddot) + B (c_dot_ref - c_dot) + K (c_ref - c)   (eq. 20-21)
//           follower  (M c_ddot + B c_dot + K (c - c_anchor) - f) / m  (eq. 17-18; / m: same units)
// Objectives are sums of squared sparse rows (condensing.hpp): H = sum w a a', g = sum w b a
// (the 1/2 of the solver's objective absorbs the factor 2). The ZMP objective is rotation
// invariant and is summed in world axes; the constraints are rotated into the local frames.
#include <cstdint>

#include "fw/wpg/condensing.hpp"
#include "fw/wpg/settings.hpp"
#include "solvers/qp/dense_qp.hpp"

namespace cocarry::wpg {

/// QP storage; kN: variable capacity (kMaxVars for every mode, kVarsWithoutWrench without eq. 22's
/// wrench variables).
template <typename S, int kN = kMaxVars>
using MpcProblem = qp::Problem<S, kN, 0, kZmpRows>;

/// Mode-specific reference of the tracking term for the samples 1..N.
template <typename S>
struct TrackingReference {
  Vec2<S> velocity{Vec2<S>::Zero()};        ///< standard: v_ref; leader: c_dot_ref
  Vec2<S> position[kHorizon];               ///< leader: c_ref(t_k)
  Vec2<S> anchor{Vec2<S>::Zero()};          ///< follower: rest position of the stiffness K
  /// Recovery plan (generator.hpp): whatever the mode, the tracking term is w_stop ||c_dot||^2
  /// on both axes (come to rest); the mode's wrench still enters the ZMP (eq. 7).
  bool stop{false};
  /// Relaxed recovery: the ZMP rows (eq. 14) are left free; only the w3 term keeps the ZMP near
  /// its support (always feasible).
  bool zmp_free{false};
  /// Walking direction [rad]: w1 acts along it, w1 * w_track_lateral across it (0: world x, y).
  S track_yaw{0};
};

/// Everything H and C depend on besides the Settings (fixed after init): the eq. 7 coefficients
/// of each sample (Z_u and the wrench columns), the footstep each sample's ZMP refers to and the
/// yaws of the frames (rotations of the rows and of the footstep chain). x0, the references, the
/// predicted wrench and the bounds only enter g and the row / variable bounds.
template <typename S>
struct MatrixInputs {
  ZmpCoefficients<S> coef[kHorizon]{};
  std::int8_t footstep[kHorizon]{};
  S sample_yaw[kHorizon]{};
  S step_yaw[kMaxFootsteps + 1]{};  ///< [0]: footstep 0 (known), then the planned yaws
  S track_yaw{0};                   ///< TrackingReference::track_yaw (rotates the w1 rows)

  static MatrixInputs of(const Condensing<S>& cd, const Schedule<S>& sc, S track_yaw = S(0)) {
    MatrixInputs m;
    m.track_yaw = track_yaw;
    for (int k = 0; k < kHorizon; ++k) {
      m.coef[k] = cd.coefficients(k);
      m.footstep[k] = sc.sample[k].footstep;
      m.sample_yaw[k] = sc.sample[k].yaw;
    }
    m.step_yaw[0] = sc.foot0_pose.yaw;
    for (int j = 1; j <= kMaxFootsteps; ++j) m.step_yaw[j] = sc.step[j].yaw;
    return m;
  }
  bool operator==(const MatrixInputs& o) const {
    for (int k = 0; k < kHorizon; ++k) {
      if (coef[k].zeta != o.coef[k].zeta || coef[k].beta != o.coef[k].beta || coef[k].gamma != o.coef[k].gamma ||
          footstep[k] != o.footstep[k] || sample_yaw[k] != o.sample_yaw[k]) {
        return false;
      }
    }
    for (int j = 0; j <= kMaxFootsteps; ++j) {
      if (step_yaw[j] != o.step_yaw[j]) return false;
    }
    return track_yaw == o.track_yaw;
  }
};

/// What assemble_mpc() writes.
enum class Assembly : std::uint8_t {
  kAll = 0,          ///< resize, H, C, g and every bound
  kVectorsOnly = 1,  ///< g and the bounds only: `qp` already holds H and C of equal MatrixInputs
};

/// Fills `qp` (resized to the mode's n and 2N rows). Writes every entry it uses, so the result
/// is bit-identical for identical inputs. With Assembly::kVectorsOnly, H and C are left as they
/// are (the caller guarantees they were assembled from equal MatrixInputs and the same Settings)
/// and only the O(nnz) work per row remains (no O(nnz^2) Hessian products, no zeroing).
/// Returns false (and leaves `qp` alone) when the mode's n exceeds the capacity kN.
template <typename S, int kN>
bool assemble_mpc(const Settings<S>& st, const Condensing<S>& cd, const Schedule<S>& sc,
                  const WrenchPrediction<S>& pred, const AxisState<S> (&x0)[2], const TrackingReference<S>& ref,
                  MpcProblem<S, kN>& qp, Assembly part = Assembly::kAll);

extern template bool assemble_mpc<double, kMaxVars>(const Settings<double>&, const Condensing<double>&, const Schedule<double>&,
                                                const WrenchPrediction<double>&, const AxisState<double> (&)[2],
                                                const TrackingReference<double>&, MpcProblem<double, kMaxVars>&, Assembly);
extern template bool assemble_mpc<double, kVarsWithoutWrench>(const Settings<double>&, const Condensing<double>&, const Schedule<double>&,
                                                const WrenchPrediction<double>&, const AxisState<double> (&)[2],
                                                const TrackingReference<double>&, MpcProblem<double, kVarsWithoutWrench>&, Assembly);
extern template bool assemble_mpc<float, kMaxVars>(const Settings<float>&, const Condensing<float>&, const Schedule<float>&,
                                                const WrenchPrediction<float>&, const AxisState<float> (&)[2],
                                                const TrackingReference<float>&, MpcProblem<float, kMaxVars>&, Assembly);
extern template bool assemble_mpc<float, kVarsWithoutWrench>(const Settings<float>&, const Condensing<float>&, const Schedule<float>&,
                                                const WrenchPrediction<float>&, const AxisState<float> (&)[2],
                                                const TrackingReference<float>&, MpcProblem<float, kVarsWithoutWrench>&, Assembly);

}  // namespace cocarry::wpg
