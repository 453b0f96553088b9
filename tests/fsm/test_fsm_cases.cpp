// The six-case table against the spec's descriptions (Sect. 2.1.3, Sect. 5) and the suggested
// objects (`typical_half_extents`), the taxonomy labels against the case's own geometry
// (classified here from the stances, with the spec's definitions of near / far and front / side /
// back), and the world targets against poses worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "fw/fsm/carry_task.hpp"
#include "fw/fsm/targets.hpp"

namespace {

using namespace cocarry;
using namespace cocarry::fsm;

struct SpecRow {
  CaseId id;
  RelativeTranslation translation;
  Facing a, b;  // the spec's orientation pair, unordered (Table 1 is symmetric)
  GraspType grasp;
};

// Sect. 2.1.3, verbatim: "table: far, front-front, hand grasp; pipe-shoulder: far, front-back,
// body grasp; stretcher: far, front-back, hand grasp; bucket: near, side-side, hand grasp;
// pipe-side: far, front-back, body grasp; pipe-front: far, side-side, body grasp."
constexpr SpecRow kSpec[] = {
    {CaseId::kTable, RelativeTranslation::kFar, Facing::kFront, Facing::kFront, GraspType::kHand},
    {CaseId::kPipeShoulder, RelativeTranslation::kFar, Facing::kFront, Facing::kBack, GraspType::kBody},
    {CaseId::kStretcher, RelativeTranslation::kFar, Facing::kFront, Facing::kBack, GraspType::kHand},
    {CaseId::kBucket, RelativeTranslation::kNear, Facing::kSide, Facing::kSide, GraspType::kHand},
    {CaseId::kPipeSide, RelativeTranslation::kFar, Facing::kFront, Facing::kBack, GraspType::kBody},
    {CaseId::kPipeFront, RelativeTranslation::kFar, Facing::kSide, Facing::kSide, GraspType::kBody},
};

TEST(CarryCases, TableRowsAreTheSpecsSixCasesInOrder) {
  ASSERT_EQ(kCaseCount, 6);
  for (int i = 0; i < kCaseCount; ++i) EXPECT_EQ(static_cast<int>(kCarryCases[i].id), i);
  EXPECT_STREQ(carry_case(CaseId::kStretcher).name, "stretcher");
  EXPECT_STREQ(carry_case(CaseId::kPipeFront).name, "pipe_front");
}

TEST(CarryCases, TaxonomyLabelsMatchSection2_1_3) {
  for (const SpecRow& r : kSpec) {
    const CarryCase& c = carry_case(r.id);
    EXPECT_EQ(c.translation, r.translation) << c.name;
    EXPECT_EQ(c.grasp, r.grasp) << c.name;
    const bool same = c.robot_facing == r.a && c.partner_facing == r.b;
    const bool swapped = c.robot_facing == r.b && c.partner_facing == r.a;
    EXPECT_TRUE(same || swapped) << c.name << ": " << to_string(c.robot_facing) << "-" << to_string(c.partner_facing);
  }
}

TEST(CarryCases, RolesOfTheSpecsExperimentsAndTheFrontBackRule) {
  // Sect. 5.2: shoulder-mounted and front-wrap as leader, stretcher and bucket as follower.
  EXPECT_EQ(carry_case(CaseId::kPipeShoulder).default_role, Role::kLeader);
  EXPECT_EQ(carry_case(CaseId::kPipeFront).default_role, Role::kLeader);
  EXPECT_EQ(carry_case(CaseId::kStretcher).default_role, Role::kFollower);
  EXPECT_EQ(carry_case(CaseId::kBucket).default_role, Role::kFollower);
  // Sect. 2.1.3: a front-facing robot is the better follower, a back-facing one the better leader.
  for (const CarryCase& c : kCarryCases) {
    if (c.robot_facing == Facing::kBack) {
      EXPECT_EQ(c.default_role, Role::kLeader) << c.name;
    }
    if (c.robot_facing == Facing::kFront && c.partner_facing == Facing::kBack) {
      EXPECT_EQ(c.default_role, Role::kFollower) << c.name;
    }
  }
}

TEST(CarryCases, HandCountsAndOneHandedVariants) {
  // Fig. 7: one-handed shoulder-mounted and front-wrap; the bucket's handle takes one hand; the
  // stretcher's and the table's two handles / edge two.
  EXPECT_EQ(hand_count(carry_case(CaseId::kTable), HandVariant::kTwoHanded), 2);
  EXPECT_EQ(hand_count(carry_case(CaseId::kStretcher), HandVariant::kTwoHanded), 2);
  EXPECT_EQ(hand_count(carry_case(CaseId::kBucket), HandVariant::kOneHanded), 1);
  EXPECT_EQ(hand_count(carry_case(CaseId::kPipeFront), HandVariant::kTwoHanded), 2);
  EXPECT_EQ(hand_count(carry_case(CaseId::kPipeFront), HandVariant::kOneHanded), 1);
  EXPECT_EQ(hand_count(carry_case(CaseId::kPipeShoulder), HandVariant::kOneHanded), 1);
  EXPECT_EQ(hand_count(carry_case(CaseId::kPipeShoulder), HandVariant::kTwoHanded), 2);
  EXPECT_TRUE(supports(carry_case(CaseId::kPipeFront), HandVariant::kOneHanded));
  EXPECT_FALSE(supports(carry_case(CaseId::kBucket), HandVariant::kTwoHanded));
  EXPECT_FALSE(supports(carry_case(CaseId::kStretcher), HandVariant::kOneHanded));
  // The shoulder alone (no hand): only the shoulder-mounted case, with its body frame and no hand.
  for (const CarryCase& c : kCarryCases) {
    EXPECT_EQ(supports(c, HandVariant::kNoHand), c.id == CaseId::kPipeShoulder) << c.name;
  }
  EXPECT_EQ(hand_count(carry_case(CaseId::kPipeShoulder), HandVariant::kNoHand), 0);
  GraspTarget t[kMaxGraspPoints];
  ASSERT_EQ(grasp_targets(carry_case(CaseId::kPipeShoulder), HandVariant::kNoHand, Eigen::Vector3d(1.25, 0.06, 0.06),
                          ObjectPose{}, GraspPose::kContact, t),
            1);
  EXPECT_EQ(t[0].frame, BodyFrame::kRightShoulder);
  for (const CarryCase& c : kCarryCases) {
    EXPECT_TRUE(supports(c, c.default_variant)) << c.name;
    for (HandVariant v : {HandVariant::kTwoHanded, HandVariant::kOneHanded}) {
      if (supports(c, v)) {
        EXPECT_GE(hand_count(c, v), 1) << c.name << ": the squeeze guard needs a sensed wrist";
      }
    }
  }
}

TEST(CarryCases, GraspFramesMatchTheGraspType) {
  for (const CarryCase& c : kCarryCases) {
    ASSERT_GE(c.point_count, 1);
    ASSERT_LE(c.point_count, kMaxGraspPoints);
    int body_frames = 0;
    for (int i = 0; i < c.point_count; ++i) body_frames += wrist_sensor_index(c.points[i].frame) < 0 ? 1 : 0;
    // Sect. 2.1.1: a hand grasp has contacts on the hands only; a body grasp uses other parts.
    if (c.grasp == GraspType::kHand) {
      EXPECT_EQ(body_frames, 0) << c.name;
    }
    if (c.grasp == GraspType::kBody) {
      EXPECT_GE(body_frames, 1) << c.name;
    }
    // Only hand-borne grasps claim the wrists see the weight (Sect. 5.2: no sensing elsewhere).
    if (c.grasp == GraspType::kHand) {
      EXPECT_TRUE(c.weight_on_wrists) << c.name;
    }
  }
}

// Bearing of `other` seen from `self` (stance heading), in [0, pi].
double bearing(const Stance& self, const Stance& other) {
  const double dir = std::atan2(other.y - self.y, other.x - self.x);
  return std::fabs(wrap_angle(dir - self.yaw));
}

// Sect. 2.1.2's classes with a human-like FOV: nominal FOV +-45 deg, extended (turning the head
// and torso, same stance) +-135 deg; "near" = within reach: two arm's lengths and torsos, 1.0 m.
Facing classify_facing(double b) { return b <= kPi / 4 ? Facing::kFront : (b <= 3 * kPi / 4 ? Facing::kSide : Facing::kBack); }

TEST(CarryCases, LabelsFollowFromTheStancesGeometry) {
  for (const CarryCase& c : kCarryCases) {
    const Eigen::Vector3d h(c.typical_half_extents[0], c.typical_half_extents[1], c.typical_half_extents[2]);
    const ObjectPose at_origin{};
    const Stance robot = stance_target(c.robot_stance, h, at_origin);
    const Stance partner = stance_target(c.partner_stance, h, at_origin);
    EXPECT_EQ(classify_facing(bearing(robot, partner)), c.robot_facing) << c.name;
    EXPECT_EQ(classify_facing(bearing(partner, robot)), c.partner_facing) << c.name;
    const double d = std::hypot(partner.x - robot.x, partner.y - robot.y);
    EXPECT_EQ(d < 1.0 ? RelativeTranslation::kNear : RelativeTranslation::kFar, c.translation) << c.name << " d=" << d;
    // The robot is at the object's -x end, the partner at the +x end (frame O's convention).
    EXPECT_LT(robot.x, partner.x) << c.name;
  }
}

TEST(CarryCases, TargetsAreWithinAJvrc1SizedRobotsReach) {
  // JVRC-1: shoulders 0.2 m either side of the body axis at 1.3 m, arm ~0.65 m; chest ~1.0-1.3 m.
  for (const CarryCase& c : kCarryCases) {
    for (HandVariant v : {HandVariant::kTwoHanded, HandVariant::kOneHanded}) {
      if (!supports(c, v)) continue;
      const Eigen::Vector3d h(c.typical_half_extents[0], c.typical_half_extents[1], c.typical_half_extents[2]);
      ObjectPose o;
      o.position = Eigen::Vector3d(0, 0, c.typical_height);
      const Stance s = stance_target(c.robot_stance, h, o);
      GraspTarget t[kMaxGraspPoints];
      for (GraspPose which : {GraspPose::kContact, GraspPose::kPregrasp}) {
        const int n = grasp_targets(c, v, h, o, which, t);
        ASSERT_GE(n, 1);
        for (int i = 0; i < n; ++i) {
          const int w = wrist_sensor_index(t[i].frame);
          if (w >= 0) {
            const double side = w == 0 ? -0.2 : 0.2;
            const Eigen::Vector3d shoulder(s.x - std::sin(s.yaw) * side, s.y + std::cos(s.yaw) * side, 1.3);
            EXPECT_LT((t[i].position - shoulder).norm(), 0.65) << c.name << " " << to_string(t[i].frame);
            EXPECT_GT(t[i].position.z(), 0.6) << c.name << " " << to_string(t[i].frame);
          } else {
            EXPECT_GT(t[i].position.z(), 0.9) << c.name << " " << to_string(t[i].frame);
            EXPECT_LT(t[i].position.z(), 1.4) << c.name << " " << to_string(t[i].frame);
            const double horizontal = std::hypot(t[i].position.x() - s.x, t[i].position.y() - s.y);
            EXPECT_LT(horizontal, 0.35) << c.name << " " << to_string(t[i].frame) << ": on the body";
          }
        }
      }
    }
  }
}

TEST(CarryCases, ContactNormalsPointToTheApproachSide) {
  // The frame's z axis (force on the robot) must point from the object towards where the body
  // part comes from: the pregrasp side of the contact. This ties each rpy to its retreat.
  for (const CarryCase& c : kCarryCases) {
    const Eigen::Vector3d h(c.typical_half_extents[0], c.typical_half_extents[1], c.typical_half_extents[2]);
    GraspTarget contact[kMaxGraspPoints], pre[kMaxGraspPoints];
    const ObjectPose o{};
    const int n = grasp_targets(c, c.default_variant, h, o, GraspPose::kContact, contact);
    ASSERT_EQ(grasp_targets(c, c.default_variant, h, o, GraspPose::kPregrasp, pre), n);
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d z = contact[i].orientation * Eigen::Vector3d::UnitZ();
      const Eigen::Vector3d out = pre[i].position - contact[i].position;
      EXPECT_GT(out.norm(), 0.04) << c.name << ": pregrasp is a real waypoint";
      EXPECT_LT(out.norm(), 0.15) << c.name;
      EXPECT_GT(z.dot(out.normalized()), 0.5) << c.name << " " << to_string(contact[i].frame);
      EXPECT_NEAR((-contact[i].approach).dot(out.normalized()), 1.0, 1e-12) << c.name;
    }
  }
}

TEST(CarryCases, SpecificGeometryOfThreeCases) {
  // Stretcher: the rear handles are the ends of the poles, (-hx, -+hy) at handle height.
  const CarryCase& st = carry_case(CaseId::kStretcher);
  EXPECT_EQ(st.points[0].frame, BodyFrame::kRightHand);
  EXPECT_DOUBLE_EQ(st.points[0].contact.scale[0], -1.0);
  EXPECT_DOUBLE_EQ(st.points[0].contact.scale[1], -1.0);
  // Bucket: side by side, same heading (both stances at +90 deg in O).
  const CarryCase& b = carry_case(CaseId::kBucket);
  EXPECT_DOUBLE_EQ(b.robot_stance.yaw, b.partner_stance.yaw);
  // Pipe-shoulder: the right shoulder carries it, the robot faces away from the partner.
  const CarryCase& ps = carry_case(CaseId::kPipeShoulder);
  EXPECT_EQ(ps.points[0].frame, BodyFrame::kRightShoulder);
  EXPECT_NEAR(std::fabs(ps.robot_stance.yaw), kPi, 1e-12);
  // Pipe-front: the chest is a contact (front-wrap, Sect. 5.1).
  EXPECT_EQ(carry_case(CaseId::kPipeFront).points[0].frame, BodyFrame::kChest);
}

TEST(Targets, StretcherTargetsInTheWorldWorkedByHand) {
  // Object (stretcher, h = (1.0, 0.3, 0.03)) at (2, 1, 0.8), yawed +90 deg: O's x is world +y.
  const CarryCase& c = carry_case(CaseId::kStretcher);
  const Eigen::Vector3d h(1.0, 0.3, 0.03);
  ObjectPose o;
  o.position = Eigen::Vector3d(2.0, 1.0, 0.8);
  o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  // Stance (-hx - 0.25, 0) in O -> world (2 - 0, 1 - 1.25); heading +90 deg.
  const Stance s = stance_target(c.robot_stance, h, o);
  EXPECT_NEAR(s.x, 2.0, 1e-12);
  EXPECT_NEAR(s.y, -0.25, 1e-12);
  EXPECT_NEAR(s.yaw, kPi / 2, 1e-12);
  // Right handle (-1, -0.3, 0) in O -> world (2 + 0.3, 1 - 1, 0.8); pregrasp 0.08 m above.
  GraspTarget t[kMaxGraspPoints];
  ASSERT_EQ(grasp_targets(c, HandVariant::kTwoHanded, h, o, GraspPose::kContact, t), 2);
  EXPECT_EQ(t[0].frame, BodyFrame::kRightHand);
  EXPECT_NEAR((t[0].position - Eigen::Vector3d(2.3, 0.0, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t[1].position - Eigen::Vector3d(1.7, 0.0, 0.8)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t[0].approach - Eigen::Vector3d(0, 0, -1)).norm(), 0.0, 1e-12);
  // Palm down, fingers along the heading (world +y).
  EXPECT_NEAR((t[0].orientation * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((t[0].orientation * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, 1)).norm(), 0.0, 1e-12);
  ASSERT_EQ(grasp_targets(c, HandVariant::kTwoHanded, h, o, GraspPose::kPregrasp, t), 2);
  EXPECT_NEAR((t[0].position - Eigen::Vector3d(2.3, 0.0, 0.88)).norm(), 0.0, 1e-12);
}

TEST(Targets, HalfExtentsScaleTheTargets) {
  // A stretcher twice as long: the handles and the stance move back by the extra 1.0 m.
  const CarryCase& c = carry_case(CaseId::kStretcher);
  const ObjectPose o{};
  GraspTarget a[kMaxGraspPoints], b[kMaxGraspPoints];
  ASSERT_EQ(grasp_targets(c, HandVariant::kTwoHanded, Eigen::Vector3d(1.0, 0.3, 0.03), o, GraspPose::kContact, a), 2);
  ASSERT_EQ(grasp_targets(c, HandVariant::kTwoHanded, Eigen::Vector3d(2.0, 0.3, 0.03), o, GraspPose::kContact, b), 2);
  EXPECT_NEAR(b[0].position.x() - a[0].position.x(), -1.0, 1e-12);
  EXPECT_NEAR(b[0].position.y() - a[0].position.y(), 0.0, 1e-12);
  const Stance s1 = stance_target(c.robot_stance, Eigen::Vector3d(1.0, 0.3, 0.03), o);
  const Stance s2 = stance_target(c.robot_stance, Eigen::Vector3d(2.0, 0.3, 0.03), o);
  EXPECT_NEAR(s2.x - s1.x, -1.0, 1e-12);
}

TEST(Targets, WrapAngleAndYaw) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(yaw_of(Eigen::Quaterniond(Eigen::AngleAxisd(-2.0, Eigen::Vector3d::UnitZ()))), -2.0, 1e-12);
}

TEST(CarryTask, ValidateRejectsUnsupportedVariantsAndBadSizes) {
  for (int i = 0; i < kCaseCount; ++i) EXPECT_EQ(default_task(static_cast<CaseId>(i)).validate(), Status::kOk);
  CarryTask t = default_task(CaseId::kBucket);
  t.variant = HandVariant::kTwoHanded;
  EXPECT_EQ(t.validate(), Status::kInvalidInput);
  t = default_task(CaseId::kTable);
  t.half_extents.y() = 0.0;
  EXPECT_EQ(t.validate(), Status::kInvalidInput);
  t.half_extents.y() = std::nan("");
  EXPECT_EQ(t.validate(), Status::kInvalidInput);
  t.half_extents.y() = 6.0;
  EXPECT_EQ(t.validate(), Status::kInvalidInput);
  t = default_task(CaseId::kTable);
  t.case_id = CaseId::kCount;
  EXPECT_EQ(t.validate(), Status::kInvalidInput);
}

}  // namespace
