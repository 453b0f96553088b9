#pragma once
// The collaborative-carrying taxonomy (spec Sect. 2.1) as types: the object-agent relation (grasp
// type, Sect. 2.1.1) and the agent-agent relation (relative translation and orientation,
// Sect. 2.1.2, Table 1), plus the robot's role and the body frames a grasp uses.
#include <cstdint>

namespace cocarry::fsm {

/// Sect. 2.1.1: contact points on the hand/gripper only, or on other body parts too.
enum class GraspType : std::uint8_t {
  kHand = 0,  ///< table, stretcher, bucket: gripper poses on handles / edges
  kBody = 1,  ///< pipe-shoulder, pipe-side, pipe-front: arms, shoulder, chest form the gripper
};

/// Sect. 2.1.2: is the other agent physically reachable (haptic communication possible)?
enum class RelativeTranslation : std::uint8_t {
  kNear = 0,  ///< the other agent is within reach
  kFar = 1,   ///< the other agent is out of reach
};

/// Sect. 2.1.2: where the other agent is in one agent's field of view (FOV).
enum class Facing : std::uint8_t {
  kFront = 0,  ///< in the nominal FOV
  kSide = 1,   ///< only in the extended FOV (looking around without changing stance)
  kBack = 2,   ///< outside the extended FOV
};

/// Team coordination (Sect. 3.2): which walking pattern generator the robot carries with.
enum class Role : std::uint8_t {
  kLeader = 0,    ///< eq. 20-22: tracks its own intention
  kFollower = 1,  ///< eq. 17-19: impedance on the partner's force
};

/// Two-handed grasp or the spec's one-handed variant (Sect. 5.1, Fig. 7); for a body grasp also
/// the body frame alone (no hand: pipe_shoulder on a robot whose arm cannot reach the beam).
enum class HandVariant : std::uint8_t {
  kTwoHanded = 0,
  kOneHanded = 1,
  kNoHand = 2,
};

/// Operational frames p_gr,i on the robot body (Sect. 4.3.3). Only the wrists carry F/T sensors
/// (Sect. 5.2): the other frames' contact forces are not measured.
enum class BodyFrame : std::uint8_t {
  kRightHand = 0,      ///< right gripper (wrist F/T: grasp point 1 of the estimator)
  kLeftHand = 1,       ///< left gripper (wrist F/T: grasp point 2)
  kChest = 2,          ///< front of the chest (front-wrap)
  kRightShoulder = 3,  ///< top of the right shoulder (shoulder-mounted)
  kRightUpperArm = 4,  ///< inner side of the right upper arm (pipe clamped at the side)
  kCount
};

inline constexpr int kBodyFrameCount = static_cast<int>(BodyFrame::kCount);

/// Index of the wrist F/T sensor of a frame (the estimator's hand_force order: right, left), or -1.
constexpr int wrist_sensor_index(BodyFrame f) {
  return f == BodyFrame::kRightHand ? 0 : (f == BodyFrame::kLeftHand ? 1 : -1);
}

constexpr const char* to_string(GraspType g) { return g == GraspType::kHand ? "hand" : "body"; }
constexpr const char* to_string(RelativeTranslation t) { return t == RelativeTranslation::kNear ? "near" : "far"; }
constexpr const char* to_string(Facing f) {
  switch (f) {
    case Facing::kFront: return "front";
    case Facing::kSide: return "side";
    case Facing::kBack: return "back";
  }
  return "?";
}
constexpr const char* to_string(Role r) { return r == Role::kLeader ? "leader" : "follower"; }
constexpr const char* to_string(HandVariant v) {
  switch (v) {
    case HandVariant::kTwoHanded: return "two_handed";
    case HandVariant::kOneHanded: return "one_handed";
    case HandVariant::kNoHand: return "no_hand";
  }
  return "?";
}
constexpr const char* to_string(BodyFrame f) {
  switch (f) {
    case BodyFrame::kRightHand: return "right_hand";
    case BodyFrame::kLeftHand: return "left_hand";
    case BodyFrame::kChest: return "chest";
    case BodyFrame::kRightShoulder: return "right_shoulder";
    case BodyFrame::kRightUpperArm: return "right_upper_arm";
    case BodyFrame::kCount: break;
  }
  return "?";
}

}  // namespace cocarry::fsm
