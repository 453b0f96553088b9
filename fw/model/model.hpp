// Model: the constant description of a robot, in the scalar S, with compile-time capacities
// (NB bodies = floating base + joints, NF frames) and run-time counts <= them. The firmware robot
// is built from its generated constexpr tables with NB, NF exact (fw/model/robot.hpp); the
// run-time path (cocarry-model) uses larger capacities. One implementation of every algorithm
// serves both (fw/model/algorithms.hpp).
#pragma once

#include <Eigen/Core>

#include "fw/core/status.hpp"
#include "fw/model/model_tables.hpp"

namespace cocarry::model {

template <typename S, int NB, int NF>
struct Model {
  static_assert(NB >= 1 && NF >= 1, "a model has at least its base and one frame");
  static constexpr int kMaxBodies = NB;
  static constexpr int kMaxJoints = NB - 1;
  static constexpr int kMaxNq = NB + 6;  ///< 7 (base position + quaternion) + joints
  static constexpr int kMaxNv = NB + 5;  ///< 6 (base twist) + joints
  static constexpr int kMaxFrames = NF;
  using Scalar = S;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using ConfigVector = Eigen::Matrix<S, kMaxNq, 1>;
  using TangentVector = Eigen::Matrix<S, kMaxNv, 1>;

  int nbodies = 0;  ///< 1 + number of joints
  int njoints = 0;
  int nq = 0;
  int nv = 0;
  int nframes = 0;

  int parent[NB] = {};
  JointType type[NB] = {};
  signed char axis_code[NB] = {};     ///< 0, 1, 2 when the axis is exactly +x, +y, +z, else -1 (fast path)
  bool placement_identity[NB] = {};   ///< placement_R is exactly the identity (fast path)
  Vec3 axis[NB];
  Mat3 placement_R[NB];  ///< parent_R_joint at q = 0
  Vec3 placement_p[NB];  ///< [m] joint origin in the parent frame
  S mass[NB] = {};       ///< [kg]
  Vec3 first_moment[NB]; ///< [kg m] mass * com, body frame
  Mat3 inertia_origin[NB];  ///< [kg m^2] rotational inertia about the body origin, body axes
  Vec3 com_local[NB];    ///< [m]
  S lower[NB] = {}, upper[NB] = {}, velocity_limit[NB] = {}, effort_limit[NB] = {};

  int frame_body[NF] = {};
  Mat3 frame_R[NF];
  Vec3 frame_p[NF];

  S total_mass = S(0);
  Vec3 gravity;          ///< [m/s^2] world frame, (0, 0, -9.81)
  const RobotTables* tables = nullptr;  ///< names, kinds, surfaces (not copied)
};

namespace detail {
template <typename S>
Eigen::Matrix<S, 3, 3> mat3_from(const double (&r)[9]) {
  Eigen::Matrix<S, 3, 3> m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = static_cast<S>(r[3 * i + j]);
  return m;
}
template <typename S>
Eigen::Matrix<S, 3, 1> vec3_from(const double (&r)[3]) {
  return Eigen::Matrix<S, 3, 1>(static_cast<S>(r[0]), static_cast<S>(r[1]), static_cast<S>(r[2]));
}
inline bool finite_all(const double* x, int n) {
  for (int i = 0; i < n; ++i) {
    if (!(x[i] - x[i] == 0.0)) return false;  // NaN or Inf (no <cmath> dependence)
  }
  return true;
}
}  // namespace detail

/// Fills `m` from tables. kCapacityExceeded if the tables do not fit NB/NF, kInvalidInput for a
/// parent that does not precede its child, a non-finite number or a non-positive merged mass.
/// `m` is left untouched on failure.
template <typename S, int NB, int NF>
[[nodiscard]] Status build_model(const RobotTables& t, Model<S, NB, NF>& m) {
  if (t.nbodies < 1 || t.nframes < 0) return Status::kInvalidInput;
  if (t.nbodies > NB || t.nframes > NF) return Status::kCapacityExceeded;
  for (int b = 0; b < t.nbodies; ++b) {
    const BodyRecord& r = t.bodies[b];
    if (b == 0 ? (r.parent != -1 || r.type != JointType::kFreeFlyer)
               : (r.parent < 0 || r.parent >= b || r.type == JointType::kFreeFlyer))
      return Status::kInvalidInput;
    if (!detail::finite_all(r.axis, 3) || !detail::finite_all(r.R, 9) || !detail::finite_all(r.p, 3) ||
        !detail::finite_all(r.com, 3) || !detail::finite_all(r.inertia, 6) || !(r.mass > 0.0) ||
        !detail::finite_all(&r.mass, 1))
      return Status::kInvalidInput;
  }
  for (int f = 0; f < t.nframes; ++f) {
    const FrameRecord& r = t.frames[f];
    if (r.body < 0 || r.body >= t.nbodies || !detail::finite_all(r.R, 9) || !detail::finite_all(r.p, 3))
      return Status::kInvalidInput;
  }
  m.nbodies = t.nbodies;
  m.njoints = t.nbodies - 1;
  m.nq = 7 + m.njoints;
  m.nv = 6 + m.njoints;
  m.nframes = t.nframes;
  m.total_mass = S(0);
  using Vec3 = typename Model<S, NB, NF>::Vec3;
  using Mat3 = typename Model<S, NB, NF>::Mat3;
  for (int b = 0; b < NB; ++b) {
    if (b >= t.nbodies) {  // unused capacity: inert, never visited
      m.parent[b] = -1;
      m.axis_code[b] = -1;
      m.placement_identity[b] = false;
      m.axis[b].setZero();
      m.placement_R[b].setIdentity();
      m.placement_p[b].setZero();
      m.first_moment[b].setZero();
      m.inertia_origin[b].setZero();
      m.com_local[b].setZero();
      continue;
    }
    const BodyRecord& r = t.bodies[b];
    m.parent[b] = r.parent;
    m.type[b] = r.type;
    m.axis[b] = detail::vec3_from<S>(r.axis);
    m.placement_R[b] = detail::mat3_from<S>(r.R);
    m.placement_p[b] = detail::vec3_from<S>(r.p);
    m.axis_code[b] = -1;
    for (int k = 0; k < 3; ++k) {
      if (r.axis[k] == 1.0 && r.axis[(k + 1) % 3] == 0.0 && r.axis[(k + 2) % 3] == 0.0)
        m.axis_code[b] = static_cast<signed char>(k);
    }
    m.placement_identity[b] = m.placement_R[b] == Mat3::Identity();
    m.mass[b] = static_cast<S>(r.mass);
    const Vec3 c = detail::vec3_from<S>(r.com);
    m.com_local[b] = c;
    m.first_moment[b] = m.mass[b] * c;
    Mat3 ic;
    ic << S(r.inertia[0]), S(r.inertia[3]), S(r.inertia[4]),  //
        S(r.inertia[3]), S(r.inertia[1]), S(r.inertia[5]),     //
        S(r.inertia[4]), S(r.inertia[5]), S(r.inertia[2]);
    // Parallel axis: I_o = I_c + m (|c|^2 1 - c c^T).
    m.inertia_origin[b] = ic + m.mass[b] * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    m.lower[b] = static_cast<S>(r.lower);
    m.upper[b] = static_cast<S>(r.upper);
    m.velocity_limit[b] = static_cast<S>(r.velocity);
    m.effort_limit[b] = static_cast<S>(r.effort);
    m.total_mass += m.mass[b];
  }
  for (int f = 0; f < NF; ++f) {
    if (f >= t.nframes) {
      m.frame_body[f] = 0;
      m.frame_R[f].setIdentity();
      m.frame_p[f].setZero();
      continue;
    }
    m.frame_body[f] = t.frames[f].body;
    m.frame_R[f] = detail::mat3_from<S>(t.frames[f].R);
    m.frame_p[f] = detail::vec3_from<S>(t.frames[f].p);
  }
  m.gravity = Vec3(S(0), S(0), S(-9.81));
  m.tables = &t;
  return Status::kOk;
}

}  // namespace cocarry::model
