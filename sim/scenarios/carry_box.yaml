# A 5 kg box held in front with both hands (grasp welds once the squeeze completes), the human
# partner holds its far end as a compliant follower (benchmark case "carrying with the partner").
name: carry_box
description: "posture hold: a 5 kg box in both hands, the partner holds its far end as a compliant follower (benchmark)"
duration: 10.0
robot:
  posture:
    R_SHOULDER_P: 0.0
    L_SHOULDER_P: 0.0
    R_SHOULDER_R: 0.0
    L_SHOULDER_R: 0.0
    R_ELBOW_P: -1.57
    L_ELBOW_P: -1.57
object:
  kind: box
  mass: 5.0
  size: [0.3, 0.4, 0.3]
  grasp:
    type: hands
    hands: [right, left]
    time: 0.0
human:
  behaviour: follower
  handle: human
  stiffness: 3000
  damping: 150
  follower_damping: 60
controller:
  kind: posture_hold   # a plant test: the SIL board's posture PD, not the firmware
