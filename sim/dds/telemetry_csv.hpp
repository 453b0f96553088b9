#pragma once
// The per-tick telemetry cocarry-fw writes (--out) and the two-process test compares with an
// in-process run: tick, phase, tick status, estimated CoM, measured ZMP, QP iterations, carrying
// FSM state and gripper command, joint encoders, full precision.
#include <cstdio>

#include "fw/app/telemetry.hpp"
#include "fw/model/robot.hpp"

namespace cocarry::silrun {

inline void write_csv_header(std::FILE* f) {
  std::fprintf(f, "tick,phase,tick_status,com_x,com_y,com_z,zmp_x,zmp_y,qp_iterations,fsm_state,gripper");
  for (int j = 0; j < model::kNjoints; ++j) std::fprintf(f, ",q%d", j);
  std::fprintf(f, "\n");
}

inline void write_csv_row(std::FILE* f, const app::TelemetryRecord& r) {
  std::fprintf(f, "%llu,%u,%u,%.17g,%.17g,%.17g,%.17g,%.17g,%u,%u,%u", static_cast<unsigned long long>(r.tick),
               static_cast<unsigned>(r.phase), static_cast<unsigned>(r.tick_status), r.com_est[0], r.com_est[1],
               r.com_est[2], r.zmp_meas[0], r.zmp_meas[1], static_cast<unsigned>(r.qp_iterations),
               static_cast<unsigned>(r.fsm_state), static_cast<unsigned>(r.gripper));
  for (int j = 0; j < model::kNjoints; ++j) std::fprintf(f, ",%.17g", r.q[j]);
  std::fprintf(f, "\n");
}

}  // namespace cocarry::silrun
