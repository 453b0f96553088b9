// The one input check of the algorithms: finite q, v and a unit base quaternion.
#pragma once

#include "fw/core/status.hpp"
#include "fw/model/model.hpp"

namespace cocarry::model {

/// kInvalidInput if q or v has a non-finite entry in its first nq / nv entries or the base
/// quaternion's norm is off by more than 1e-3; data is not touched.
template <typename S, int NB, int NF>
[[nodiscard]] Status check_state(const Model<S, NB, NF>& m, const typename Model<S, NB, NF>::ConfigVector& q,
                   const typename Model<S, NB, NF>::TangentVector& v) {
  for (int i = 0; i < m.nq; ++i)
    if (!(q[i] - q[i] == S(0))) return Status::kInvalidInput;
  for (int i = 0; i < m.nv; ++i)
    if (!(v[i] - v[i] == S(0))) return Status::kInvalidInput;
  const S n2 = q.template segment<4>(3).squaredNorm();
  if (n2 < S(0.998) || n2 > S(1.002)) return Status::kInvalidInput;
  return Status::kOk;
}

}  // namespace cocarry::model
