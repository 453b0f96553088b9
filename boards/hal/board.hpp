#pragma once
// The board "concept" (C++17: a compile-time trait instead of a virtual interface).
// A Board B is any class with:
//   cocarry::Status B::wait_next_frame();                 block until the next 5 ms frame starts
//   cocarry::Status B::read(hal::SensorFrame& out);       newest sensed state (kStale/kCorrupt/kFault
//                                                         tell the worst thing seen; out is filled
//                                                         anyway, per-sample valid flags say what)
//   cocarry::Status B::write(const hal::CommandFrame& c); send the joint targets; on a bad frame
//                                                         nothing is sent and the last good one stays
//   std::uint32_t B::frame_counter() const;  std::uint32_t B::missed_frames() const;
//   std::uint16_t B::model_joint_count() const;
// The firmware is a template over B (or holds a concrete board): no heap, no RTTI required.
#include <cstdint>
#include <type_traits>
#include <utility>

#include "boards/hal/frames.hpp"
#include "fw/core/status.hpp"

namespace cocarry::hal {

template <class B, class = void>
struct is_board : std::false_type {};

template <class B>
struct is_board<
    B, std::void_t<decltype(std::declval<B&>().wait_next_frame()),
                   decltype(std::declval<B&>().read(std::declval<SensorFrame&>())),
                   decltype(std::declval<B&>().write(std::declval<const CommandFrame&>())),
                   decltype(std::declval<const B&>().frame_counter()),
                   decltype(std::declval<const B&>().missed_frames()),
                   decltype(std::declval<const B&>().model_joint_count())>>
    : std::bool_constant<
          std::is_same_v<decltype(std::declval<B&>().wait_next_frame()), Status> &&
          std::is_same_v<decltype(std::declval<B&>().read(std::declval<SensorFrame&>())), Status> &&
          std::is_same_v<decltype(std::declval<B&>().write(std::declval<const CommandFrame&>())),
                         Status>> {};

template <class B>
constexpr bool is_board_v = is_board<B>::value;

}  // namespace cocarry::hal
