# Bucket (typical bucket: 0.3 m diameter, 6 kg, handle at 0.7 m; side by side, same heading): the
# robot's right hand and the partner's hand share the one handle, 4 cm either side of its middle.
# Both grip by a point grasp / with no angular stiffness, so the split of the weight follows from
# the moment balance (test_sim_statics); the robot's right arm hangs in the standing posture.
name: bucket
description: "posture hold: a 6 kg bucket's handle shared by the robot's right hand and the partner, side by side (statics)"
duration: 10.0
object:
  kind: bucket
  mass: 6.0
  grasp: {type: hands, hands: [right], first_hand: point}
human:
  behaviour: hold
  handle: human
  angular_stiffness: 0
  angular_damping: 0.5
controller:
  kind: posture_hold   # a plant test: the SIL board's posture PD, not the firmware
