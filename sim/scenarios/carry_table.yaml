# Carrying FSM, table case (far, front-front, hand grasp; typical object: 1.2 x 0.7 m top, 0.75 m
# high, 10 kg), the robot leading. The table rests on its legs 1.6 m in front of the robot; the
# partner stands across it. The firmware's FSM (controller.carry) walks the robot to its stance,
# puts both hands on the near short edge (pregrasp, squeeze: the SIL gripper closes when a palm is
# within 12 mm of its handle), lifts the table 0.10 m with the partner, carries it 2.5 m forward
# at 0.1 m/s (the partner is a compliant follower walking backwards), stops, places it and
# releases it. The object's pose reaches the firmware as a perception input until it is held.
name: carry_table
description: "carrying FSM, table (far, front-front, both hands), robot leading 2.5 m at 0.1 m/s; the partner follows; place, release"
duration: 70.0
controller:
  kind: firmware
  ramp_time: 1.0
  carry:
    case: table
    role: leader
    lead_velocity: [0.1, 0.0, 0.0]
    carry_distance: 2.5
    commands:
      - {t: 2.0, request: start}
object:
  kind: table
  mass: 10.0
  position: [1.6, 0.0, 0.73]       # body frame = top centre; the legs stand on the ground
  # handles on the top's mid-plane, 4 cm in from the near edge, at the FSM's contact points
  handles: {robot_right: [-0.56, -0.175, 0.0], robot_left: [-0.56, 0.175, 0.0], human: [0.5, 0.0, 0.0]}
  grasp: {type: hands, hands: [right, left], by: gripper, capture_distance: 0.012}
human:
  behaviour: follower
  handle: human
  stiffness: 1000
  damping: 60
  follower_damping: 60
  angular_stiffness: 0
  angular_damping: 0.5
  cooperate: {lift: 0.10, lift_speed: 0.15}
