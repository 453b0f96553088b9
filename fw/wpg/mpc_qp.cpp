#include "fw/wpg/mpc_qp.hpp"

#include <cmath>

namespace cocarry::wpg {

namespace {

/// H += w a a' (lower triangle, unless only the vectors are assembled), g += w b a.
template <typename S, int kN>
void accumulate(const SparseRow<S>& r, S w, bool matrices, MpcProblem<S, kN>& qp) {
  for (int a = 0; a < r.nnz; ++a) {
    const int ia = r.idx[a];
    const S wa = w * r.val[a];
    qp.g(ia) += wa * r.constant;
    if (!matrices) continue;
    // Each unordered pair once, written to the lower triangle (indices are distinct).
    for (int b = 0; b < a; ++b) {
      const int ib = r.idx[b];
      qp.H(ia > ib ? ia : ib, ia > ib ? ib : ia) += wa * r.val[b];
    }
    qp.H(ia, ia) += wa * r.val[a];
  }
}

/// a0 c + a1 c_dot + a2 c_ddot of one axis at sample k + 1, as one row.
template <typename S>
SparseRow<S> com_combination(const Condensing<S>& cd, int k, int axis, const AxisState<S>& x0, S a0, S a1, S a2) {
  SparseRow<S> r;
  for (int i = 0; i <= k; ++i) {
    r.push(VarLayout::jerk(axis, i), a0 * cd.U(0)(k, i) + a1 * cd.U(1)(k, i) + a2 * cd.U(2)(k, i));
  }
  r.constant = a0 * cd.P(0).row(k).dot(x0) + a1 * cd.P(1).row(k).dot(x0) + a2 * cd.P(2).row(k).dot(x0);
  return r;
}

}  // namespace

template <typename S, int kN>
bool assemble_mpc(const Settings<S>& st, const Condensing<S>& cd, const Schedule<S>& sc,
                  const WrenchPrediction<S>& pred, const AxisState<S> (&x0)[2], const TrackingReference<S>& ref,
                  MpcProblem<S, kN>& qp, Assembly part) {
  VarLayout lay;
  lay.wrench = st.mode == Mode::kLeaderWithWrench;
  const int n = lay.n();
  if (n > kN) return false;
  const bool matrices = part == Assembly::kAll || qp.n != n || qp.m != kZmpRows;
  if (matrices) {
    qp.resize(n, 0, kZmpRows);
  } else {
    qp.g.setZero(n);  // every bound below is rewritten
  }

  // Standard WPG: no wrench at all (Sect. 3.2.2).
  WrenchPrediction<S> none;
  for (int k = 0; k < kHorizon; ++k) {
    none.force[k].setZero();
    none.torque[k].setZero();
  }
  const WrenchPrediction<S>& wrench = st.mode == Mode::kStandard ? none : pred;

  // w2 ||u~||^2 (eq. 11).
  for (int i = 0; i < kJerkVars; ++i) {
    if (matrices) qp.H(i, i) += st.w_jerk;
    qp.set_var_range(i, -st.max_jerk, st.max_jerk);
  }

  for (int k = 0; k < kHorizon; ++k) {
    const SparseRow<S> ex = cd.zmp_relative_row(k, 0, x0, sc, wrench, lay.wrench);
    const SparseRow<S> ey = cd.zmp_relative_row(k, 1, x0, sc, wrench, lay.wrench);
    // w3 ||z~||^2 (eq. 12); a relaxed recovery centres the unconstrained ZMP much harder.
    const S wz = ref.zmp_free ? st.w_zmp_relaxed : st.w_zmp;
    accumulate(ex, wz, matrices, qp);
    accumulate(ey, wz, matrices, qp);
    // eq. 14 in the local frame of the support foot.
    const Eigen::Matrix<S, 2, 2> R = core::rotation_2d(sc.sample[k].yaw);
    const SampleFrame<S>& fr = sc.sample[k];
    for (int a = 0; a < 2; ++a) {
      const int row = 2 * k + a;
      if (matrices) {
        for (int i = 0; i < ex.nnz; ++i) qp.C(row, ex.idx[i]) += R(0, a) * ex.val[i];
        for (int i = 0; i < ey.nnz; ++i) qp.C(row, ey.idx[i]) += R(1, a) * ey.val[i];
      }
      const S c = R(0, a) * ex.constant + R(1, a) * ey.constant;
      if (ref.zmp_free) {
        qp.set_row_free(row);
      } else {
        qp.set_row_range(row, fr.lo(a) - c, fr.hi(a) - c);
      }
    }
    // w1 tracking term, split along the walking direction (the lateral factor acts across it).
    // r_across: the follower's rows with imp_damping_across (when on) for the row across it.
    SparseRow<S> r[2], r_across[2];
    const bool across = st.mode == Mode::kFollower && st.imp_damping_across > S(0);
    for (int axis = 0; axis < 2; ++axis) {
      if (ref.stop) {
        accumulate(com_combination(cd, k, axis, x0[axis], S(0), S(1), S(0)), st.w_stop, matrices, qp);
        continue;
      }
      switch (st.mode) {
        case Mode::kStandard:
          r[axis] = com_combination(cd, k, axis, x0[axis], S(0), S(1), S(0));
          r[axis].constant -= ref.velocity(axis);
          break;
        case Mode::kLeader:
        case Mode::kLeaderWithWrench: {
          const S B = st.lead_damping[axis], K = st.lead_stiffness[axis];
          r[axis] = com_combination(cd, k, axis, x0[axis], -K, -B, S(-1));
          r[axis].constant += B * ref.velocity(axis) + K * ref.position[k](axis);
          break;
        }
        case Mode::kFollower: {
          const S im = S(1) / st.mass;
          r[axis] = com_combination(cd, k, axis, x0[axis], st.imp_stiffness[axis] * im, st.imp_damping[axis] * im,
                                    st.imp_mass[axis] * im);
          r[axis].constant -= (st.imp_stiffness[axis] * ref.anchor(axis) + pred.force[k](axis)) * im;
          if (across) {
            r_across[axis] = com_combination(cd, k, axis, x0[axis], st.imp_stiffness[axis] * im,
                                             st.imp_damping_across * im, st.imp_mass[axis] * im);
            r_across[axis].constant -= (st.imp_stiffness[axis] * ref.anchor(axis) + pred.force[k](axis)) * im;
          }
          break;
        }
      }
    }
    if (ref.stop) continue;
    const S w_lat = st.w_track * st.w_track_lateral;
    const SparseRow<S>* rl = across ? r_across : r;  // the rows the lateral one is made of
    if (ref.track_yaw == S(0)) {
      accumulate(r[0], st.w_track, matrices, qp);
      accumulate(rl[1], w_lat, matrices, qp);
    } else {
      const S c = std::cos(ref.track_yaw), sn = std::sin(ref.track_yaw);
      SparseRow<S> fwd = r[0], lat = rl[0];
      fwd.scale(c);
      fwd.append_scaled(r[1], sn);
      lat.scale(-sn);
      lat.append_scaled(rl[1], c);
      accumulate(fwd, st.w_track, matrices, qp);
      accumulate(lat, w_lat, matrices, qp);
    }
  }

  // Footsteps (eq. 16): bounded; the regulariser pulls them to the nominal step.
  for (int j = 1; j <= kMaxFootsteps; ++j) {
    const PlannedFootstep<S>& f = sc.step[j];
    for (int c = 0; c < 2; ++c) {
      const int i = VarLayout::step(j, c);
      const S wr = c == 0 ? st.w_footstep : st.w_footstep + st.w_footstep_lateral;
      if (matrices) qp.H(i, i) += wr;
      qp.g(i) -= wr * f.nominal(c);
      // A footstep no sample refers to is decoupled from every other term: its optimum is its
      // nominal value exactly, and its bounds stay inactive (no active-set work for it).
      qp.set_var_range(i, f.lo(c), f.hi(c));
    }
  }

  // Wrench in x (eq. 22): minimised and bounded.
  if (lay.wrench) {
    for (int k = 0; k < kHorizon; ++k) {
      for (int c = 0; c < kWrenchVars; ++c) {
        const int i = VarLayout::wrench_var(k, c);
        const bool force = c < 2;
        if (matrices) qp.H(i, i) += force ? st.w_wrench_force : st.w_wrench_torque;
        const S lim = force ? st.wrench_force_max : st.wrench_torque_max;
        qp.set_var_range(i, -lim, lim);
      }
    }
  }

  // Mirror the lower triangle (the solver reads the lower one; tests and tools read both).
  if (!matrices) return true;
  for (int c = 0; c < n; ++c) {
    for (int r = c + 1; r < n; ++r) qp.H(c, r) = qp.H(r, c);
  }
  return true;
}

template bool assemble_mpc<double, kMaxVars>(const Settings<double>&, const Condensing<double>&, const Schedule<double>&,
                                         const WrenchPrediction<double>&, const AxisState<double> (&)[2],
                                         const TrackingReference<double>&, MpcProblem<double, kMaxVars>&, Assembly);
template bool assemble_mpc<double, kVarsWithoutWrench>(const Settings<double>&, const Condensing<double>&, const Schedule<double>&,
                                         const WrenchPrediction<double>&, const AxisState<double> (&)[2],
                                         const TrackingReference<double>&, MpcProblem<double, kVarsWithoutWrench>&, Assembly);
template bool assemble_mpc<float, kMaxVars>(const Settings<float>&, const Condensing<float>&, const Schedule<float>&,
                                         const WrenchPrediction<float>&, const AxisState<float> (&)[2],
                                         const TrackingReference<float>&, MpcProblem<float, kMaxVars>&, Assembly);
template bool assemble_mpc<float, kVarsWithoutWrench>(const Settings<float>&, const Condensing<float>&, const Schedule<float>&,
                                         const WrenchPrediction<float>&, const AxisState<float> (&)[2],
                                         const TrackingReference<float>&, MpcProblem<float, kVarsWithoutWrench>&, Assembly);

}  // namespace cocarry::wpg
