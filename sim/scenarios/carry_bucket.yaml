# Carrying FSM, bucket case (near, side-side, hand grasp; typical object: 0.3 m diameter, 6 kg,
# handle at 0.7 m), the robot following as in the spec's experiments. The bucket stands on the
# floor 1 m to the robot's left-front; the robot walks and turns to stand beside it (heading +y),
# takes its half of the shared handle with the right hand (SIL gripper within 12 mm), lifts with
# the partner, who then walks 0.1 m/s along +y and stops 27 s into the carry; the robot follows,
# its mission asks for the place after 2.2 m; place, release.
name: carry_bucket
description: "carrying FSM, bucket (near, side-side, right hand), robot following the partner 2.2 m; place, release"
duration: 75.0
controller:
  kind: firmware
  ramp_time: 1.0
  carry:
    case: bucket
    role: follower
    carry_distance: 2.2
    fsm: {approach_gain: 1.0}
    commands:
      - {t: 2.0, request: start}
object:
  kind: bucket
  mass: 6.0
  size: [0.3, 0.3, 0.35]
  position: [0.6, 1.0, 0.175]
  # the shared handle 0.35 m above the rim's centre: the robot's half and the partner's half
  handles: {robot_right: [-0.075, 0.0, 0.525], human: [0.075, 0.0, 0.525]}
  grasp: {type: hands, hands: [right], by: gripper, capture_distance: 0.012}
human:
  behaviour: leader
  handle: human
  speed: 0.1
  heading: [0.0, 1.0, 0.0]
  start: 1.0
  pauses: [[27.0, 1000.0]]
  stiffness: 1000
  damping: 60
  angular_stiffness: 0
  angular_damping: 0.5
  cooperate: {lift: 0.10, lift_speed: 0.15}
