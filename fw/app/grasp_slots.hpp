#pragma once
// fw/fsm's body frames on the firmware robot: each fsm::BodyFrame is a grasp frame of the model
// (toolchain/robots/jvrc1.yaml), and a carrying task's frames map onto the whole-body controller's
// grasp points p_gr,i (Sect. 4.3.3): slot 0 the right hand (the object anchor), slot 1 the left
// hand, slot 2 the case's body frame (chest, shoulder or upper arm) when it has one. A body frame
// is a contact point without a force sensor (Sect. 5.2): it takes part in the set-point and hold
// tasks like a hand (eq. 46-50), the guarded squeeze cannot latch it (no measured force), so it
// moves to its contact set point; the squeeze's force criterion is the wrists' (fw/fsm).
//
// Cases the firmware carries with a body frame: pipe_front (chest, both hands or the right one)
// and pipe_shoulder on the shoulder alone (variant no_hand: the shoulder is then the object
// anchor), shown end to end in SIL. pipe_shoulder with a hand and pipe_side are refused
// (refusal() says why).
#include <cstdint>

#include "fw/core/status.hpp"
#include "fw/fsm/carry_cases.hpp"
#include "fw/fsm/carry_task.hpp"
#include "fw/model/robot.hpp"
#include "fw/wbc/settings.hpp"

namespace cocarry::app {

inline constexpr int kHandSlots = 2;  ///< WBC grasp points 0 (right hand), 1 (left hand)
inline constexpr int kBodySlot = 2;   ///< WBC grasp point of the case's body frame

/// The model frame of an fsm::BodyFrame (one name per frame, defined in jvrc1.yaml).
constexpr const char* model_frame_name(fsm::BodyFrame f) {
  switch (f) {
    case fsm::BodyFrame::kRightHand: return "RightGrasp";
    case fsm::BodyFrame::kLeftHand: return "LeftGrasp";
    case fsm::BodyFrame::kChest: return "Chest";
    case fsm::BodyFrame::kRightShoulder: return "RightShoulder";
    case fsm::BodyFrame::kRightUpperArm: return "RightUpperArm";
    case fsm::BodyFrame::kCount: break;
  }
  return "";
}

/// The body (non-hand) frame a task uses, fsm::BodyFrame::kCount if none. A case uses at most one
/// (kCarryCases); `count` says how many it lists (more than one: the firmware refuses the task).
constexpr fsm::BodyFrame body_frame_of(const fsm::CarryTask& t, int* count = nullptr) {
  const fsm::CarryCase& c = fsm::carry_case(t.case_id);
  fsm::BodyFrame f = fsm::BodyFrame::kCount;
  int n = 0;
  for (int i = 0; i < c.point_count && i < fsm::kMaxGraspPoints; ++i) {
    if (!fsm::uses(c.points[i], t.variant) || fsm::wrist_sensor_index(c.points[i].frame) >= 0) continue;
    if (n++ == 0) f = c.points[i].frame;
  }
  if (count != nullptr) *count = n;
  return f;
}

/// A body grasp no hand takes part in (pipe_shoulder, variant no_hand): the body frame is then the
/// WBC's object anchor (assign_grasp_slots()).
constexpr bool body_is_anchor(const fsm::CarryTask& t) {
  const fsm::CarryCase& c = fsm::carry_case(t.case_id);
  return c.grasp == fsm::GraspType::kBody && fsm::hand_count(c, t.variant) == 0;
}

/// Why the firmware cannot carry a task, or nullptr when it can.
constexpr const char* refusal(const fsm::CarryTask& t) {
  int n = 0;
  const fsm::BodyFrame f = body_frame_of(t, &n);
  if (n > 1) return "more than one body frame in one grasp (the controller has one body slot)";
  if (f == fsm::BodyFrame::kRightShoulder && t.variant != fsm::HandVariant::kNoHand)
    return "pipe_shoulder with a hand: no reaching posture (raising the right arm to the beam makes the "
           "upper arm intersect the beam resting on the shoulder); variant no_hand carries it on the shoulder alone";
  if (f == fsm::BodyFrame::kRightUpperArm)
    return "pipe_side: the upper-arm clamp (a pipe pressed from above against the right hand) has no "
           "reaching posture on the firmware robot yet";
  return nullptr;
}

/// Puts the task's frames into the whole-body controller's grasp points: the hands in slots 0 / 1,
/// the body frame, if any, in slot 2 (n_grasp 3), else n_grasp 2. Not real-time.
template <typename S>
Status assign_grasp_slots(const fsm::CarryTask& t, wbc::WbcSettings<S>& w) {
  if (refusal(t) != nullptr) return Status::kInvalidInput;
  const model::RobotTables& tab = model::robot::kTables;
  w.grasp_frame[0] = model::find_frame(tab, model_frame_name(fsm::BodyFrame::kRightHand));
  w.grasp_frame[1] = model::find_frame(tab, model_frame_name(fsm::BodyFrame::kLeftHand));
  if (w.grasp_frame[0] < 0 || w.grasp_frame[1] < 0) return Status::kInvalidInput;
  w.n_grasp = kHandSlots;
  w.object_anchor = 0;
  w.n_hold = -1;
  w.grasp_frame[kBodySlot] = -1;
  const fsm::BodyFrame f = body_frame_of(t);
  if (f != fsm::BodyFrame::kCount) {
    w.grasp_frame[kBodySlot] = model::find_frame(tab, model_frame_name(f));
    if (w.grasp_frame[kBodySlot] < 0) return Status::kInvalidInput;
    w.n_grasp = kBodySlot + 1;
    w.n_hold = kHandSlots;  // the hands hold together; the body contact slides on the object
    if (body_is_anchor(t)) {
      w.object_anchor = kBodySlot;  // no hand holds the object: the lift and place move the body frame
      w.n_hold = 0;                 // and no hand is tied to anything
    }
  }
  return Status::kOk;
}

}  // namespace cocarry::app
