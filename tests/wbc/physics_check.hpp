#pragma once
// Independent physics checks of one controller tick (any robot): foot accelerations from a fresh
// forward pass with the solution's qddot (eq. 42), full dynamics through RNEA (not the CRBA/nle
// the controller used) against S' tau + sum J_c' f_c, friction cones, torque limits.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "fw/model/algorithms.hpp"
#include "fw/wbc/whole_body_controller.hpp"

namespace cocarry::wbc::testing {

struct PhysicsResidual {
  double foot_acc = 0.0;   ///< max |foot acceleration| over the feet in contact [m/s^2, rad/s^2]
  double dynamics = 0.0;   ///< max |RNEA - (S' tau + J' f)| / max(1, |RNEA|)
};

template <typename S, int NB, int NF>
PhysicsResidual check_tick_physics(const model::Model<S, NB, NF>& m, const WholeBodyController<S, NB, NF>& wbc,
                                   const typename model::Model<S, NB, NF>::ConfigVector& q,
                                   const typename model::Model<S, NB, NF>::TangentVector& v,
                                   const SubtaskConfig& cfg) {
  using Data = model::Data<S, NB, NF>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using TV = typename model::Model<S, NB, NF>::TangentVector;
  constexpr int kNj = WholeBodyController<S, NB, NF>::kNj;
  const auto& s = wbc.settings();
  const auto& out = wbc.output();
  PhysicsResidual res;
  static Data d;  // large: static storage
  for (int foot = 0; foot < kFeet; ++foot) {
    if (!cfg.contact[foot]) continue;
    model::forward_kinematics(m, d, q, v, out.qdd);
    const auto acc = model::frame_bias_acceleration(m, d, s.foot_frame[foot], model::ReferenceFrame::kWorldAligned);
    res.foot_acc = std::max(res.foot_acc, static_cast<double>(acc.cwiseAbs().maxCoeff()));
  }
  const TV tau_full = model::rnea(m, d, q, v, out.qdd);
  TV rhs = TV::Zero();
  rhs.template tail<kNj>() = out.tau;
  model::forward_kinematics(m, d, q);
  for (int foot = 0; foot < kFeet; ++foot) {
    typename Data::Matrix6xNv J;
    model::frame_jacobian(m, d, s.foot_frame[foot], model::ReferenceFrame::kWorldAligned, J);
    const Vec3 n = d.oRf[s.foot_frame[foot]].col(2);
    for (int c = 0; c < kFootCorners; ++c) {
      const Vec3 r = d.oRf[s.foot_frame[foot]] * s.foot_corners[foot][c];
      const Vec3& f = out.contact_force[foot][c];
      rhs += J.template topRows<3>().transpose() * f + J.template bottomRows<3>().transpose() * r.cross(f);
      if (!cfg.contact[foot]) {
        EXPECT_EQ(f.norm(), S(0));
      }
      const S fn = f.dot(n);
      EXPECT_GE(fn, S(-1e-9));
      EXPECT_LE((f - fn * n).norm(), s.friction_coefficient * fn + S(1e-9));  // friction cone
    }
  }
  const double scale = std::max(1.0, static_cast<double>(tau_full.cwiseAbs().maxCoeff()));
  res.dynamics = static_cast<double>((tau_full - rhs).cwiseAbs().maxCoeff()) / scale;
  for (int j = 0; j < kNj; ++j) {
    EXPECT_LE(std::abs(out.tau(j)), s.torque_limit_scale * m.effort_limit[j + 1] + S(1e-9)) << "joint " << j;
  }
  return res;
}

}  // namespace cocarry::wbc::testing
