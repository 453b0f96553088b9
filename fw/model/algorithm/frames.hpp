// World placements of the model's frames (conventions: algorithms.hpp).
#pragma once

#include "fw/model/data.hpp"
#include "fw/model/model.hpp"

namespace cocarry::model {

/// World placement of every frame (data.oRf, data.opf). Requires forward_kinematics.
template <typename S, int NB, int NF>
void update_frame_placements(const Model<S, NB, NF>& m, Data<S, NB, NF>& d) {
  for (int f = 0; f < m.nframes; ++f) {
    const int b = m.frame_body[f];
    d.oRf[f].noalias() = d.oR[b] * m.frame_R[f];
    d.opf[f].noalias() = d.op[b] + d.oR[b] * m.frame_p[f];
  }
}

/// World placement of one frame. Requires forward_kinematics.
template <typename S, int NB, int NF>
void update_frame_placement(const Model<S, NB, NF>& m, Data<S, NB, NF>& d, int frame) {
  const int b = m.frame_body[frame];
  d.oRf[frame].noalias() = d.oR[b] * m.frame_R[frame];
  d.opf[frame].noalias() = d.op[b] + d.oR[b] * m.frame_p[frame];
}

}  // namespace cocarry::model
