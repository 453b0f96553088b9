#pragma once
// The six carrying cases of spec Sect. 2.1.3 (Fig. 1) as a constexpr table. Each case is the
// taxonomy triple (translation, orientation, grasp type) plus the targets the FSM derives from it
// (Sect. 2.2): the robot's stance relative to the object (and where the partner stands), the
// pregrasp / squeeze poses of the grasp frames p_gr,i (eq. 46-47), the lift height, the number of
// hands (one-handed variants, Sect. 5.1, Fig. 7) and the default role.
//
// Object frame O: origin at the centre of the object's bounding box, x from the robot's end
// towards the partner's end (the carrying axis), z up, y = z x x. Every position is given against
// the object's half-extents h = (hx, hy, hz): p = scale (.) h + offset, so one case fits any
// object size. Offsets are for a JVRC-1-sized robot (1.7 m, shoulders ~1.3 m, hands ~0.8-1.0 m,
// arm ~0.6 m).
//
// Grasp frame convention: z is the contact normal, pointing from the object into the robot's
// body part (the direction of the contact force on the robot); for a hand, x runs along the
// fingers. Orientation targets are roll-pitch-yaw relative to the robot's stance heading frame,
// identity = palm down, fingers forward (the whole-body controller maps this frame onto the
// model's hand / body frames with a fixed offset).
#include <cstdint>

#include "fw/fsm/taxonomy.hpp"

namespace cocarry::fsm {

inline constexpr int kMaxGraspPoints = 4;  ///< p_gr,i per case (the whole-body controller's capacity)
inline constexpr double kPi = 3.14159265358979323846;

enum class CaseId : std::uint8_t {
  kTable = 0,
  kPipeShoulder = 1,
  kStretcher = 2,
  kBucket = 3,
  kPipeSide = 4,
  kPipeFront = 5,
  kCount
};
inline constexpr int kCaseCount = static_cast<int>(CaseId::kCount);

/// Bit of a HandVariant in a variant mask.
constexpr std::uint8_t variant_bit(HandVariant v) { return static_cast<std::uint8_t>(1u << static_cast<unsigned>(v)); }
inline constexpr std::uint8_t kTwoHandedOnly = variant_bit(HandVariant::kTwoHanded);
inline constexpr std::uint8_t kOneHandedOnly = variant_bit(HandVariant::kOneHanded);
inline constexpr std::uint8_t kBothVariants = kTwoHandedOnly | kOneHandedOnly;
inline constexpr std::uint8_t kNoHandOnly = variant_bit(HandVariant::kNoHand);

/// A point of the object frame relative to the half-extents: p = scale (.) h + offset.
struct ScaledPoint {
  double scale[3];   ///< [-] per axis, multiplies (hx, hy, hz)
  double offset[3];  ///< [m]
};

/// A robot (or partner) stance: sole-midpoint position on the ground and heading, object frame.
struct StanceSpec {
  ScaledPoint position;  ///< z unused (the stance is on the ground)
  double yaw;            ///< [rad] heading relative to the object's x axis
};

/// One operational frame p_gr,i of a grasp (Sect. 4.3.3-4.3.4).
struct GraspPointSpec {
  BodyFrame frame;
  ScaledPoint contact;    ///< p_grdes,i of the squeeze (eq. 47): the contact on the object, frame O
  double retreat[3];      ///< [m] pregrasp = contact + retreat (eq. 46), frame O; -retreat is the approach
  double rpy[3];          ///< [rad] roll, pitch, yaw of the frame relative to the stance heading
  std::uint8_t variants;  ///< HandVariant mask of the variants that use this point
};

struct CarryCase {
  CaseId id;
  const char* name;
  RelativeTranslation translation;  ///< Sect. 2.1.2
  Facing robot_facing;              ///< where the partner is in the robot's FOV
  Facing partner_facing;            ///< where the robot is in the partner's FOV
  GraspType grasp;                  ///< Sect. 2.1.1
  Role default_role;
  std::uint8_t variants;            ///< HandVariant mask this case supports
  HandVariant default_variant;
  bool weight_on_wrists;            ///< the wrist F/T see the robot's share of the weight (lift guard)
  double lift_height;               ///< [m] object raised by this much in "hold while lifting" (eq. 48)
  double typical_half_extents[3];   ///< [m] a typical object of the case (documentation, tests)
  double typical_height;            ///< [m] height of O's origin when that object rests (idem)
  StanceSpec robot_stance;
  StanceSpec partner_stance;
  GraspPointSpec points[kMaxGraspPoints];
  int point_count;
};

// Shorthands for the table below.
inline constexpr double kHalfPi = kPi / 2.0;
inline constexpr double kPalmDown[3] = {0.0, 0.0, 0.0};

// clang-format off
inline constexpr CarryCase kCarryCases[kCaseCount] = {
    // table: far, front-front, hand; both hands on the robot's short side of the top; the partner
    // faces the robot across the table. Spec role "-": follower (a front-facing robot is the
    // better follower, Sect. 2.1.3).
    {CaseId::kTable, "table", RelativeTranslation::kFar, Facing::kFront, Facing::kFront, GraspType::kHand,
     Role::kFollower, kTwoHandedOnly, HandVariant::kTwoHanded, true, 0.10, {0.60, 0.35, 0.375}, 0.375,
     {{{-1, 0, 0}, {-0.22, 0, 0}}, 0.0},
     {{{+1, 0, 0}, {+0.30, 0, 0}}, kPi},
     {{BodyFrame::kRightHand, {{-1, -0.5, 1}, {0.04, 0, -0.02}}, {-0.06, 0, 0.08}, {0, 0, 0}, kTwoHandedOnly},
      {BodyFrame::kLeftHand, {{-1, +0.5, 1}, {0.04, 0, -0.02}}, {-0.06, 0, 0.08}, {0, 0, 0}, kTwoHandedOnly},
      {}, {}},
     2},
    // pipe-shoulder: far, front-back, body; beam on the right shoulder, steadied by the right hand
    // (one-handed) or both hands in front of the shoulder, or on the shoulder alone (no_hand). The
    // robot leads facing away from the partner (back-facing: the better leader, Sect. 2.1.3).
    {CaseId::kPipeShoulder, "pipe_shoulder", RelativeTranslation::kFar, Facing::kBack, Facing::kFront,
     GraspType::kBody, Role::kLeader, kBothVariants | kNoHandOnly, HandVariant::kOneHanded, false, 0.05, {1.25, 0.06, 0.06}, 1.31,
     {{{-1, 0, 0}, {0.50, -0.20, 0}}, kPi},
     {{{+1, 0, 0}, {-0.50, -0.20, 0}}, kPi},
     {{BodyFrame::kRightShoulder, {{-1, 0, -1}, {0.50, 0, 0}}, {0, 0, -0.06}, {kPi, 0, 0}, kBothVariants | kNoHandOnly},
      {BodyFrame::kRightHand, {{-1, 0, -1}, {0.22, 0, 0}}, {0, 0, -0.08}, {kPi, 0, 0}, kBothVariants},
      {BodyFrame::kLeftHand, {{-1, 0, -1}, {0.10, 0, 0}}, {0, 0, -0.08}, {kPi, 0, 0}, kTwoHandedOnly},
      {}},
     3},
    // stretcher: far, front-back, hand; the two rear handles; the partner leads in front (Fig. 12).
    {CaseId::kStretcher, "stretcher", RelativeTranslation::kFar, Facing::kFront, Facing::kBack, GraspType::kHand,
     Role::kFollower, kTwoHandedOnly, HandVariant::kTwoHanded, true, 0.05, {1.00, 0.30, 0.03}, 0.80,
     {{{-1, 0, 0}, {-0.25, 0, 0}}, 0.0},
     {{{+1, 0, 0}, {+0.25, 0, 0}}, 0.0},
     {{BodyFrame::kRightHand, {{-1, -1, 0}, {0, 0, 0}}, {0, 0, 0.08}, {0, 0, 0}, kTwoHandedOnly},
      {BodyFrame::kLeftHand, {{-1, +1, 0}, {0, 0, 0}}, {0, 0, 0.08}, {0, 0, 0}, kTwoHandedOnly},
      {}, {}},
     2},
    // bucket: near, side-side, hand; side by side with the same heading, the robot's right hand on
    // its half of one shared handle (hz + 0.35 m above the centre: 0.7 m for a 0.35 m bucket).
    {CaseId::kBucket, "bucket", RelativeTranslation::kNear, Facing::kSide, Facing::kSide, GraspType::kHand,
     Role::kFollower, kOneHandedOnly, HandVariant::kOneHanded, true, 0.10, {0.15, 0.15, 0.175}, 0.175,
     {{{-0.5, 0, 0}, {-0.22, -0.05, 0}}, kHalfPi},
     {{{+0.5, 0, 0}, {+0.22, -0.05, 0}}, kHalfPi},
     {{BodyFrame::kRightHand, {{-0.5, 0, 1}, {0, 0, 0.35}}, {0, 0, 0.08}, {0, 0, 0}, kOneHandedOnly},
      {}, {}, {}},
     1},
    // pipe-side: far, front-back, body; pipe at the robot's right side, cradled in the right hand
    // (palm up, in front of the hip) and clamped from above by the right upper arm. Spec role "-":
    // follower (front-facing).
    {CaseId::kPipeSide, "pipe_side", RelativeTranslation::kFar, Facing::kFront, Facing::kBack, GraspType::kBody,
     Role::kFollower, kOneHandedOnly, HandVariant::kOneHanded, true, 0.05, {1.50, 0.04, 0.04}, 1.00,
     {{{-1, 0, 0}, {0.60, 0.20, 0}}, 0.0},
     {{{+1, 0, 0}, {-0.60, 0.20, 0}}, 0.0},
     {{BodyFrame::kRightUpperArm, {{-1, 0, 1}, {0.55, 0, 0}}, {0, -0.06, 0.06}, {0, 0, 0}, kOneHandedOnly},
      {BodyFrame::kRightHand, {{-1, 0, -1}, {0.90, 0, 0}}, {0, 0, -0.08}, {kPi, 0, 0}, kOneHandedOnly},
      {}, {}},
     2},
    // pipe-front: far, side-side, body; front-wrap: the object hugged against the chest, the
    // forearms under it and the hands under its far edge (palm centres a hand's half-thickness,
    // 0.03 m, below the bottom face), both arms or the right one only (Fig. 7); the robot leads
    // (Fig. 9). The arms come from below: standing in q0 the forearms pass under an object at
    // chest height, and the squeeze raises them to it (arms around its far face would have to
    // pass through it). The stance leaves 0.10 m from the sole midpoint to the near face (q0's
    // chest is 0.04 m ahead of it): the upper arms clear the face on the way in.
    {CaseId::kPipeFront, "pipe_front", RelativeTranslation::kFar, Facing::kSide, Facing::kSide, GraspType::kBody,
     Role::kLeader, kBothVariants, HandVariant::kTwoHanded, false, 0.05, {1.00, 0.125, 0.10}, 1.10,
     {{{-1, 1, 0}, {0.35, 0.10, 0}}, -kHalfPi},
     {{{+1, 1, 0}, {-0.35, 0.10, 0}}, -kHalfPi},
     {{BodyFrame::kChest, {{-1, 1, 0}, {0.35, 0, 0}}, {0, 0.08, 0}, {0, -kHalfPi, 0}, kBothVariants},
      {BodyFrame::kRightHand, {{-1, -1, -1}, {0.13, 0.02, -0.03}}, {0, 0, -0.08}, {kPi, 0, 0}, kBothVariants},
      {BodyFrame::kLeftHand, {{-1, -1, -1}, {0.57, 0.02, -0.03}}, {0, 0, -0.08}, {kPi, 0, 0}, kTwoHandedOnly},
      {}},
     3},
};
// clang-format on

constexpr const CarryCase& carry_case(CaseId id) { return kCarryCases[static_cast<int>(id)]; }
constexpr bool supports(const CarryCase& c, HandVariant v) { return (c.variants & variant_bit(v)) != 0; }
constexpr bool uses(const GraspPointSpec& p, HandVariant v) { return (p.variants & variant_bit(v)) != 0; }

/// Hands (wrist-sensed frames) a case uses in a variant.
constexpr int hand_count(const CarryCase& c, HandVariant v) {
  int n = 0;
  for (int i = 0; i < c.point_count && i < kMaxGraspPoints; ++i) {
    if (uses(c.points[i], v) && wrist_sensor_index(c.points[i].frame) >= 0) ++n;
  }
  return n;
}

constexpr const char* to_string(CaseId id) {
  return static_cast<int>(id) < kCaseCount ? kCarryCases[static_cast<int>(id)].name : "?";
}

}  // namespace cocarry::fsm
