#pragma once
// One solved MPC plan and the double buffer between the 100 ms planner and the 5 ms reader.
// The reader (higher priority, 5 ms) never sees a half-written plan: the planner writes the back
// buffer and publishes it with one atomic index store; the reader only ever reads the front.
#include <atomic>
#include <cstdint>

#include "fw/wpg/config.hpp"
#include "fw/wpg/lipm.hpp"
#include "fw/wpg/reference.hpp"
#include "fw/wpg/step_plan.hpp"
#include "fw/wpg/types.hpp"

namespace cocarry::wpg {

template <typename S>
struct PlannedStep {
  std::int64_t step_index{0};  ///< global step counter of the gait (0 = first step)
  Footstep<S> step{};
  bool free{false};            ///< optimised in this plan (else held at its nominal value)
};

template <typename S>
struct Plan {
  bool valid{false};
  std::int64_t t0_us{0};        ///< time of sample 0
  std::uint32_t sequence{0};
  GaitTiming timing{};                  ///< step timing this plan was solved for (sample() reads it)
  AxisState<S> state[2][kHorizon + 1];  ///< per axis, planned [c, c_dot, c_ddot] at samples 0..N
  S jerk[2][kHorizon]{};                ///< per axis, jerk over (t_k, t_k+1]
  Vec3<S> force[kHorizon];              ///< wrench at samples 1..N (predicted or decided)
  Vec3<S> torque[kHorizon];
  Vec3<S> force_t0{Vec3<S>::Zero()};    ///< wrench at t0 (from the previous plan): the wrench is
  Vec3<S> torque_t0{Vec3<S>::Zero()};   ///< linear between samples, so the ZMP is continuous
  PlannedStep<S> steps[kMaxFootsteps];  ///< next landings in time order
  FootPose<S> left{};                   ///< sole poses at t0 (a swinging foot: its lift-off pose)
  FootPose<S> right{};
};

template <typename S>
class PlanBuffer {
 public:
  const Plan<S>& front() const { return buf_[front_.load(std::memory_order_acquire)]; }
  Plan<S>& back() { return buf_[1u - front_.load(std::memory_order_relaxed)]; }
  /// Makes the back buffer the front one (one atomic store).
  void publish() { front_.store(1u - front_.load(std::memory_order_relaxed), std::memory_order_release); }

 private:
  Plan<S> buf_[2];
  std::atomic<std::uint32_t> front_{0};
};

}  // namespace cocarry::wpg
