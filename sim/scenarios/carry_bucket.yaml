# Carrying FSM, bucket case (near, side-side, hand grasp; typical object: 0.3 m diameter, 6 kg,
# handle at 0.7 m), the robot following as in the spec's experiments. The bucket stands on the
# floor 1 m to the robot's left-front; the robot walks and turns to stand beside it (heading +y),
# takes its half of the shared handle with the right hand (SIL gripper within 12 mm), lifts with
# the partner, who then walks 0.1 m/s along +y and stops 27 s into the carry; the robot follows;
# the operator asks for the place at 52 s (after the partner stopped); place, release.
# Choices (docs/sim.md, bucket row; docs/wpg.md "Follower across its heading"):
# - the partner's arm 150 N/m, 30 N s/m horizontally, 1000 N/m, 60 N s/m vertically (a human
#   arm: 100-1000 N/m, 20-60 N s/m). Beside the robot it acts along the robot's lateral axis at
#   hand height (0.8 m); at 1000 N/m sideways (above m g / h ~ 770 N/m) the bucket swung
#   +-0.1 m across the walk and the robot fell 4 s into the carry. A person's arm gives way
#   sideways and holds its share of the weight up: stiff vertically, compliant across.
# - follower B across its heading 10 N s/m (along it the default 200): with 200 the follower
#   pinned the ZMP at the inner sole edges and fell on its second or third step even behind a
#   partner who stood still.
# - hold_height: the carry holds the hand at the height the lift left it (with the arm held only
#   by the posture the hand rose 0.80 -> 0.86 m with the leaning torso, the wrist load grew from
#   the 29 N share to 90 N and the robot fell).
# - an operator place: the firmware's odometry under-reads the follower's walk (1.7 of 2.6 m),
#   so a mission distance would end the carry late or never.
name: carry_bucket
description: "carrying FSM, bucket (near, side-side, right hand), robot following the partner 2.6 m; operator place, release"
duration: 75.0
controller:
  kind: firmware
  ramp_time: 1.0
  tuning: {follower_lateral_damping: 10}
  carry:
    case: bucket
    role: follower
    carry_distance: 0
    hold_height: true
    fsm: {approach_gain: 1.0}
    commands:
      - {t: 2.0, request: start}
      - {t: 52.0, request: place}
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
  stiffness: 1000             # vertical: holds its share of the weight
  damping: 60
  horizontal_stiffness: 150   # sideways and along the walk: a compliant arm (see above)
  horizontal_damping: 30
  angular_stiffness: 0
  angular_damping: 0.5
  cooperate: {lift: 0.10, lift_speed: 0.15}
