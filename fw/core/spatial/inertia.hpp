#pragma once
// Spatial inertia of a rigid body expressed in a frame: mass m, centre of mass c (in that frame)
// and rotational inertia I_c about the CoM (axes of that frame).
#include <Eigen/Eigenvalues>

#include "fw/core/spatial/transform.hpp"

namespace cocarry::core {

template <typename S>
struct Inertia {
  S mass = S(0);                          ///< [kg]
  Vector3<S> com = Vector3<S>::Zero();    ///< [m]
  Matrix3<S> I_com = Matrix3<S>::Zero();  ///< about the CoM [kg m^2]

  bool is_finite() const { return std::isfinite(mass) && com.allFinite() && I_com.allFinite(); }

  /// Physically consistent: m > 0, I_com symmetric with positive principal moments satisfying
  /// the triangle inequality (I1 + I2 >= I3 for every permutation), within tol.
  bool is_physical(S tol = S(1e-9)) const {
    if (!is_finite() || !(mass > S(0))) return false;
    if ((I_com - I_com.transpose()).cwiseAbs().maxCoeff() > tol) return false;
    const Eigen::SelfAdjointEigenSolver<Matrix3<S>> eig(I_com, Eigen::EigenvaluesOnly);
    const Vector3<S> d = eig.eigenvalues();  // ascending
    return d(0) > S(0) && d(0) + d(1) + tol >= d(2);
  }

  /// 6x6 matrix in [linear; angular] order, about the frame origin:
  /// [ m I, -m [c]x ; m [c]x, I_c - m [c]x [c]x ].
  Matrix6<S> matrix() const {
    const Matrix3<S> C = skew(com);
    Matrix6<S> M;
    M.template topLeftCorner<3, 3>() = mass * Matrix3<S>::Identity();
    M.template topRightCorner<3, 3>() = -mass * C;
    M.template bottomLeftCorner<3, 3>() = mass * C;
    M.template bottomRightCorner<3, 3>() = I_com - mass * (C * C);
    return M;
  }

  /// Momentum h = I v (a force-like spatial vector).
  Force<S> operator*(const Motion<S>& m) const {
    const Vector3<S> lin = mass * (m.v + m.w.cross(com));  // m * velocity of the CoM
    return Force<S>{lin, I_com * m.w + com.cross(lin)};
  }
  /// Kinetic energy 1/2 v . (I v).
  S kinetic_energy(const Motion<S>& m) const { return S(0.5) * m.dot((*this) * m); }

  /// The same body expressed in frame a, given aXb and this inertia in b.
  Inertia transformed(const Transform<S>& aXb) const {
    return Inertia{mass, aXb.act_point(com), aXb.R * I_com * aXb.R.transpose()};
  }

  /// Two bodies rigidly joined (both in this frame): masses add, CoMs average, parallel-axis terms.
  /// A zero total mass gives the zero inertia.
  Inertia operator+(const Inertia& o) const {
    const S m = mass + o.mass;
    if (!(m > S(0))) return Inertia{};
    const Vector3<S> c = (mass * com + o.mass * o.com) / m;
    const Vector3<S> d1 = com - c, d2 = o.com - c;
    const Matrix3<S> D1 = skew(d1), D2 = skew(d2);
    return Inertia{m, c, I_com - mass * (D1 * D1) + o.I_com - o.mass * (D2 * D2)};
  }
};

}  // namespace cocarry::core
