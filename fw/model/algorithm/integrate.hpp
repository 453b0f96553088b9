// Configuration integration q (+) dv on SE(3) x R^n (conventions: algorithms.hpp).
#pragma once

#include <cmath>

#include "fw/model/algorithm/passes.hpp"

namespace cocarry::model {

/// q_out = q (+) dv: base by the SE(3) exponential of the body twist dv[0:6] (right
/// multiplication, as Pinocchio), joints by addition. q_out may alias q.
template <typename S, int NB, int NF>
void integrate(const Model<S, NB, NF>& m, const typename Model<S, NB, NF>::ConfigVector& q,
               const typename Model<S, NB, NF>::TangentVector& dv, typename Model<S, NB, NF>::ConfigVector& q_out) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  const Vec3 nu = dv.template segment<3>(0);
  const Vec3 om = dv.template segment<3>(3);
  const S t2 = om.squaredNorm();
  const S t = sqrt(t2);
  S b, c, hs, hc;  // (1 - cos t) / t^2, (t - sin t) / t^3, sin(t/2)/t, cos(t/2)
  if (t2 < S(1e-6)) {
    b = S(0.5) - t2 / S(24);
    c = S(1) / S(6) - t2 / S(120);
    hs = S(0.5) - t2 / S(48);
    hc = S(1) - t2 / S(8);
  } else {
    b = (S(1) - cos(t)) / t2;
    c = (t - sin(t)) / (t2 * t);
    hs = sin(t / S(2)) / t;
    hc = cos(t / S(2));
  }
  const Mat3 W = detail::skew<S>(om);
  const Vec3 dp = nu + b * W * nu + c * W * (W * nu);  // V(om) nu
  const Mat3 R = detail::quaternion_matrix<S>(q[3], q[4], q[5], q[6]);
  const Vec3 p_new = q.template head<3>() + R * dp;
  // Quaternion product q * exp(om / 2), (x, y, z, w) storage.
  const S x1 = q[3], y1 = q[4], z1 = q[5], w1 = q[6];
  const S x2 = hs * om.x(), y2 = hs * om.y(), z2 = hs * om.z(), w2 = hc;
  S xn = w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2;
  S yn = w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2;
  S zn = w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2;
  S wn = w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2;
  const S inv = S(1) / sqrt(xn * xn + yn * yn + zn * zn + wn * wn);
  for (int i = 7; i < m.nq; ++i) q_out[i] = q[i] + dv[i - 1];
  q_out.template head<3>() = p_new;
  q_out[3] = xn * inv;
  q_out[4] = yn * inv;
  q_out[5] = zn * inv;
  q_out[6] = wn * inv;
}

}  // namespace cocarry::model
