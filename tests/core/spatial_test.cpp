// Spatial algebra against hand-computed values and identities that hold independently of the
// implementation (power invariance, adjoint identities, matrix forms).
#include "fw/core/spatial.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "toolchain/alloc_guard/alloc_guard.hpp"

namespace {

using namespace cocarry::core;  // NOLINT
using cocarry::Status;
using V3 = Vector3<double>;
using M3 = Matrix3<double>;
using V6 = Vector6<double>;
constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class Random {
 public:
  explicit Random(unsigned seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  V3 vec(double scale = 1.0) { return V3(uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)); }
  M3 rotation() {
    Eigen::Quaterniond q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    q.normalize();
    return q.toRotationMatrix();
  }
  Transform<double> transform() { return Transform<double>{rotation(), vec(2.0)}; }
  Motion<double> motion() { return Motion<double>{vec(), vec()}; }
  Force<double> force() { return Force<double>{vec(10.0), vec(5.0)}; }
  Inertia<double> inertia() {
    // a solid box of random size and mass, rotated: physical by construction
    const double m = uniform(0.5, 5.0);
    const V3 s(uniform(0.1, 1.0), uniform(0.1, 1.0), uniform(0.1, 1.0));
    const V3 d = m / 12.0 * V3(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(), s.x() * s.x() + s.y() * s.y());
    const M3 R = rotation();
    return Inertia<double>{m, vec(0.5), R * d.asDiagonal() * R.transpose()};
  }

 private:
  std::mt19937 rng_;
};

TEST(Rotation, SkewIsTheCrossProduct) {
  const V3 a(1.0, -2.0, 3.0), b(0.5, 4.0, -1.0);
  EXPECT_TRUE((skew(a) * b).isApprox(a.cross(b)));
  EXPECT_TRUE((skew(a) + skew(a).transpose()).isZero());
  EXPECT_TRUE(unskew(skew(a)).isApprox(a));
}

TEST(Rotation, ExpOfQuarterTurnAboutZ) {
  const M3 R = so3_exp(V3(0, 0, kPi / 2));
  M3 expected;
  expected << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // x -> y, y -> -x
  EXPECT_LT((R - expected).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Rotation, ExpLogRoundTripIncludingNearZeroAndNearPi) {
  Random rnd(1);
  const double angles[] = {0.0, 1e-9, 1e-5, 0.3, 1.0, 2.5, 3.0, 3.12, kPi - 1e-6, kPi};
  for (double t : angles) {
    for (int k = 0; k < 20; ++k) {
      const V3 axis = rnd.vec().normalized();
      const V3 w = axis * t;
      const M3 R = so3_exp(w);
      ASSERT_TRUE(is_rotation(R, 1e-12)) << t;
      const V3 back = so3_log(R);
      // exp(log(R)) == R always; log(exp(w)) == w for |w| < pi (at pi, -w is equally valid)
      EXPECT_LT((so3_exp(back) - R).cwiseAbs().maxCoeff(), 1e-9) << "t = " << t;
      if (t < kPi - 1e-3) {
        EXPECT_LT((back - w).norm(), 1e-9) << "t = " << t;
      }
      EXPECT_NEAR(back.norm(), t, 1e-7) << "t = " << t;
    }
  }
}

TEST(Rotation, ExpMatchesAngleAxisForFloatToo) {
  const Eigen::Vector3f w(0.3f, -0.2f, 0.9f);
  const Eigen::Matrix3f expected = Eigen::AngleAxisf(w.norm(), w.normalized()).toRotationMatrix();
  EXPECT_LT((so3_exp(w) - expected).cwiseAbs().maxCoeff(), 1e-6f);
}

TEST(Rotation, QuaternionOfQuarterTurnAboutX) {
  const double h = std::sqrt(0.5);
  const Vector4<double> xyzw(h, 0, 0, h);
  const M3 R = quaternion_to_matrix(xyzw);
  M3 expected;
  expected << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // y -> z
  EXPECT_LT((R - expected).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((matrix_to_quaternion(R) - xyzw).norm(), 1e-15);
}

TEST(Rotation, QuaternionMatrixRoundTripWithPositiveW) {
  Random rnd(2);
  for (int i = 0; i < 100; ++i) {
    const M3 R = rnd.rotation();
    const Vector4<double> q = matrix_to_quaternion(R);
    EXPECT_GE(q(3), 0.0);
    EXPECT_NEAR(q.norm(), 1.0, 1e-14);
    EXPECT_LT((quaternion_to_matrix(q) - R).cwiseAbs().maxCoeff(), 1e-13);
  }
}

TEST(Rotation, CheckedNormalisationRejectsNaNAndNonUnit) {
  Vector4<double> q(0, 0, 0, 1.0004);
  EXPECT_EQ(normalize_quaternion_checked(q), Status::kOk);
  EXPECT_DOUBLE_EQ(q.norm(), 1.0);
  Vector4<double> bad(0, kNaN, 0, 1);
  EXPECT_EQ(normalize_quaternion_checked(bad), Status::kInvalidInput);
  EXPECT_TRUE(std::isnan(bad(1))) << "left untouched";
  Vector4<double> zero = Vector4<double>::Zero();
  EXPECT_EQ(normalize_quaternion_checked(zero), Status::kInvalidInput);
  Vector4<double> far(0, 0, 0, 2);
  EXPECT_EQ(normalize_quaternion_checked(far), Status::kInvalidInput);
  EXPECT_FALSE(is_rotation(M3(M3::Identity() * 2.0)));
  M3 reflection = M3::Identity();
  reflection(2, 2) = -1;
  EXPECT_FALSE(is_rotation(reflection));
}

TEST(Transform, HandComputedActionOnPointMotionForce) {
  // b sits at (1, 0, 0) in a, turned a quarter turn about z.
  const Transform<double> aXb{so3_exp(V3(0, 0, kPi / 2)), V3(1, 0, 0)};
  EXPECT_LT((aXb.act_point(V3(1, 0, 0)) - V3(1, 1, 0)).norm(), 1e-15);
  // b spins about its own z at 1 rad/s: a's origin (at -x from b) moves with w x r = (0,-1,0)
  const Motion<double> m = aXb.act(Motion<double>{V3::Zero(), V3(0, 0, 1)});
  EXPECT_LT((m.w - V3(0, 0, 1)).norm(), 1e-15);
  EXPECT_LT((m.v - V3(0, -1, 0)).norm(), 1e-15);
  // a 10 N weight at b's origin has a moment p x f = (0, 10, 0) about a's origin
  const Force<double> f = aXb.act(Force<double>{V3(0, 0, -10), V3::Zero()});
  EXPECT_LT((f.f - V3(0, 0, -10)).norm(), 1e-14);
  EXPECT_LT((f.n - V3(0, 10, 0)).norm(), 1e-14);
}

TEST(Transform, InverseComposeAndMatrixIdentities) {
  Random rnd(3);
  for (int i = 0; i < 50; ++i) {
    const Transform<double> X = rnd.transform(), Y = rnd.transform();
    const Transform<double> I = X.inverse() * X;
    EXPECT_LT((I.R - M3::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT(I.p.norm(), 1e-14);
    const Motion<double> m = rnd.motion();
    const Force<double> f = rnd.force();
    const V3 x = rnd.vec();
    // composition acts as successive actions, act_inv undoes act
    EXPECT_LT(((X * Y).act(m).vector() - X.act(Y.act(m)).vector()).norm(), 1e-13);
    EXPECT_LT(((X * Y).act_point(x) - X.act_point(Y.act_point(x))).norm(), 1e-13);
    EXPECT_LT((X.act_inv(X.act(m)).vector() - m.vector()).norm(), 1e-13);
    EXPECT_LT((X.act_inv(X.act(f)).vector() - f.vector()).norm(), 1e-12);
    EXPECT_LT((X.act_inv_point(X.act_point(x)) - x).norm(), 1e-13);
    EXPECT_LT((X.inverse().act(m).vector() - X.act_inv(m).vector()).norm(), 1e-13);
    // matrix forms: motions by the adjoint, forces by its inverse transpose
    EXPECT_LT((X.action_matrix() * m.vector() - X.act(m).vector()).norm(), 1e-13);
    EXPECT_LT((X.action_matrix().inverse().transpose() * f.vector() - X.act(f).vector()).norm(), 1e-11);
    EXPECT_LT((X.homogeneous() * x.homogeneous()).head<3>().isApprox(X.act_point(x)) ? 0.0 : 1.0, 0.5);
    // power is frame-independent: (X m) . (X f) == m . f
    EXPECT_NEAR(X.act(m).dot(X.act(f)), m.dot(f), 1e-11);
  }
}

TEST(Transform, FactoryRejectsNaNAndLeavesOutputUntouched) {
  Transform<double> out{M3::Identity(), V3(7, 8, 9)};
  EXPECT_EQ(Transform<double>::from_position_quaternion(V3(0, kNaN, 0), Vector4<double>(0, 0, 0, 1), out),
            Status::kInvalidInput);
  EXPECT_EQ(Transform<double>::from_position_quaternion(V3(1, 2, 3), Vector4<double>(0, 0, kNaN, 1), out),
            Status::kInvalidInput);
  EXPECT_EQ(out.p, V3(7, 8, 9));
  EXPECT_TRUE(out.is_finite());
  EXPECT_EQ(Transform<double>::from_position_quaternion(V3(1, 2, 3), Vector4<double>(0, 0, 0, 1), out), Status::kOk);
  EXPECT_EQ(out.p, V3(1, 2, 3));
  out.R(1, 1) = kNaN;
  EXPECT_FALSE(out.is_finite());
}

TEST(MotionForce, CrossProductIdentities) {
  Random rnd(4);
  for (int i = 0; i < 50; ++i) {
    const Motion<double> m1 = rnd.motion(), m2 = rnd.motion();
    const Force<double> f = rnd.force();
    EXPECT_LT(m1.cross(m1).vector().norm(), 1e-15);
    EXPECT_LT((m1.cross(m2).vector() + m2.cross(m1).vector()).norm(), 1e-14);
    // duality: (m1 x m2) . f == -m2 . (m1 x* f)
    EXPECT_NEAR(m1.cross(m2).dot(f), -m2.dot(m1.cross(f)), 1e-12);
    EXPECT_LT((motion_cross_matrix(m1) * m2.vector() - m1.cross(m2).vector()).norm(), 1e-14);
    EXPECT_LT((force_cross_matrix(m1) * f.vector() - m1.cross(f).vector()).norm(), 1e-13);
    // the cross product commutes with frame changes: X(m1 x m2) == (X m1) x (X m2)
    const Transform<double> X = rnd.transform();
    EXPECT_LT((X.act(m1.cross(m2)).vector() - X.act(m1).cross(X.act(m2)).vector()).norm(), 1e-12);
    EXPECT_LT((X.act(m1.cross(f)).vector() - X.act(m1).cross(X.act(f)).vector()).norm(), 1e-11);
  }
}

TEST(MotionForce, VectorLayoutIsLinearThenAngular) {
  const Motion<double> m{V3(1, 2, 3), V3(4, 5, 6)};
  V6 expected;
  expected << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(m.vector(), expected);
  EXPECT_EQ(Force<double>::from_vector(expected).n, V3(4, 5, 6));
  EXPECT_TRUE(m.is_finite());
  EXPECT_FALSE((Motion<double>{V3(kNaN, 0, 0), V3::Zero()}.is_finite()));
  EXPECT_FALSE((Force<double>{V3::Zero(), V3(0, 0, std::numeric_limits<double>::infinity())}.is_finite()));
}

TEST(Inertia, HandComputedPointMassEnergyAndMomentum) {
  // 2 kg point mass at (0, 1, 0) with the frame spinning at 3 rad/s about z: CoM speed 3 m/s.
  const Inertia<double> I{2.0, V3(0, 1, 0), M3::Zero()};
  const Motion<double> m{V3::Zero(), V3(0, 0, 3)};
  EXPECT_NEAR(I.kinetic_energy(m), 0.5 * 2.0 * 9.0, 1e-14);
  const Force<double> h = I * m;
  EXPECT_LT((h.f - V3(-6, 0, 0)).norm(), 1e-14);  // m * (w x c)
  EXPECT_LT((h.n - V3(0, 0, 6)).norm(), 1e-14);   // c x (m v_c) = m r^2 w
}

TEST(Inertia, MatrixFormTransformAndSum) {
  Random rnd(5);
  for (int i = 0; i < 30; ++i) {
    const Inertia<double> A = rnd.inertia(), B = rnd.inertia();
    ASSERT_TRUE(A.is_physical());
    const Matrix6<double> MA = A.matrix();
    EXPECT_LT((MA - MA.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6<double>>(MA).eigenvalues().minCoeff(), 0.0);
    const Motion<double> m = rnd.motion();
    EXPECT_LT((MA * m.vector() - (A * m).vector()).norm(), 1e-12);
    // frame change: the energy is invariant and the matrix follows X* I X^-1
    const Transform<double> X = rnd.transform();
    const Inertia<double> Aa = A.transformed(X);
    EXPECT_NEAR(Aa.kinetic_energy(X.act(m)), A.kinetic_energy(m), 1e-11);
    const Matrix6<double> Xm = X.action_matrix(), Xinv = Xm.inverse();
    EXPECT_LT((Aa.matrix() - Xinv.transpose() * MA * Xinv).cwiseAbs().maxCoeff(), 1e-10);
    // rigidly joined bodies: spatial inertias in one frame add as matrices
    EXPECT_LT(((A + B).matrix() - (MA + B.matrix())).cwiseAbs().maxCoeff(), 1e-11);
  }
}

TEST(Inertia, PhysicalConsistencyChecks) {
  const M3 rod = V3(1.0, 1.0, 0.0).asDiagonal();  // thin rod along z: I1 + I2 >= I3 holds
  EXPECT_TRUE((Inertia<double>{1.0, V3::Zero(), M3(V3(1.0, 1.0, 0.5).asDiagonal())}.is_physical()));
  EXPECT_FALSE((Inertia<double>{1.0, V3::Zero(), rod}.is_physical())) << "zero principal moment";
  EXPECT_FALSE((Inertia<double>{1.0, V3::Zero(), M3(V3(0.1, 0.1, 1.0).asDiagonal())}.is_physical()))
      << "triangle inequality violated";
  EXPECT_FALSE((Inertia<double>{-1.0, V3::Zero(), M3::Identity()}.is_physical()));
  EXPECT_FALSE((Inertia<double>{kNaN, V3::Zero(), M3::Identity()}.is_physical()));
  M3 asym = M3::Identity();
  asym(0, 1) = 0.1;
  EXPECT_FALSE((Inertia<double>{1.0, V3::Zero(), asym}.is_physical()));
  EXPECT_FALSE((Inertia<double>{1.0, V3(kNaN, 0, 0), M3::Identity()}.is_finite()));
}

TEST(Yaw, WrapAngleMatchesAnFmodOracleAtAnyMagnitude) {
  // Oracle: fmod (exact, like remainder) shifted into (-pi, pi] by hand. The modulus is the double
  // nearest 2 pi; 1e300 rad must come back in range at once (a subtract-2pi loop would not end).
  const auto oracle = [](double a) {
    double r = std::fmod(a, 2.0 * kPi);
    if (r > kPi) r -= 2.0 * kPi;
    if (r <= -kPi) r += 2.0 * kPi;
    return r;
  };
  for (const double a : {0.0, 0.3, kPi, -kPi, 3 * kPi / 2, -3 * kPi / 2, 7.0, -7.0, 1e6 + 0.25, -1e12, 1e300,
                         -1e300, std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()}) {
    const double r = wrap_angle(a);
    EXPECT_GT(r, -kPi) << a;
    EXPECT_LE(r, kPi) << a;
    EXPECT_NEAR(r, oracle(a), 1e-12) << a;
  }
  EXPECT_EQ(wrap_angle(-kPi), kPi);  // the half-open interval's closed end
  EXPECT_NEAR(wrap_angle(0.3 + 2e6 * kPi), 0.3, 1e-8);
  const float f = wrap_angle(1e30f);
  EXPECT_TRUE(f > -3.1415927f && f <= 3.1415927f) << f;
  EXPECT_NEAR(wrap_angle(7.0f), 7.0f - 2.0f * 3.14159265f, 1e-6f);
}

TEST(Yaw, NonFiniteAnglesGiveNaN) {
  EXPECT_TRUE(std::isnan(wrap_angle(std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(wrap_angle(-std::numeric_limits<double>::infinity())));
  EXPECT_TRUE(std::isnan(wrap_angle(kNaN)));
  EXPECT_TRUE(std::isnan(wrap_angle(std::numeric_limits<float>::infinity())));
  EXPECT_TRUE(std::isnan(mean_yaw(0.0, std::numeric_limits<double>::infinity())));
}

TEST(Yaw, MeanYawIsTheDirectionOfTheSummedUnitVectors) {
  Random rnd(7);
  for (int i = 0; i < 200; ++i) {
    const double a = rnd.uniform(-10.0, 10.0), b = a + rnd.uniform(-3.0, 3.0) + 2 * kPi * rnd.uniform(-3, 3);
    const double m = mean_yaw(a, b);
    const double oracle = std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b));
    EXPECT_NEAR(wrap_angle(m - oracle), 0.0, 1e-9) << a << " " << b;
    EXPECT_LE(std::abs(m - a), kPi / 2 + 1e-12);  // expressed next to a, the short way round
  }
  EXPECT_NEAR(mean_yaw(3.0, -3.0), kPi, 1e-14);  // through pi, not through 0
}

TEST(Yaw, RotationsAndYawOfAgreeWithEigen) {
  Random rnd(8);
  for (int i = 0; i < 50; ++i) {
    const double yaw = rnd.uniform(-kPi, kPi);
    const Eigen::Matrix2d R2 = rotation_2d(yaw);
    EXPECT_LT((R2 - Eigen::Rotation2Dd(yaw).toRotationMatrix()).norm(), 1e-15);
    const M3 Rz = rotation_z(yaw);
    EXPECT_LT((Rz - Eigen::AngleAxisd(yaw, V3::UnitZ()).toRotationMatrix()).norm(), 1e-15);
    // yaw of a rotation that also tilts about its own (body) x and y: the heading is unchanged
    const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, V3::UnitZ()) * Eigen::AngleAxisd(0.2, V3::UnitY()) *
                                 Eigen::AngleAxisd(-0.3, V3::UnitX());
    EXPECT_NEAR(yaw_of(q), yaw, 1e-12);
    EXPECT_NEAR(yaw_of(M3(q.toRotationMatrix())), yaw, 1e-12);
  }
}

TEST(Spatial, OperationsDoNotAllocate) {
  Random rnd(6);
  const Transform<double> X = rnd.transform();
  const Inertia<double> I = rnd.inertia();
  const Motion<double> m = rnd.motion();
  double e = 0.0;
  {
    cocarry::testing::NoAllocScope strict;
    const Inertia<double> Ia = I.transformed(X) + I;
    e = Ia.kinetic_energy(X.act(m)) + so3_log(so3_exp(m.w)).norm() + X.action_matrix().sum();
    EXPECT_EQ(strict.allocations(), 0u);
  }
  EXPECT_TRUE(std::isfinite(e));
}

}  // namespace
