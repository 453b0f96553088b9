# Carrying FSM, stretcher case (far, front-back, hand grasp; typical object: 2.0 x 0.6 m, 8 kg,
# handles at 0.8 m), the robot following as in the spec's Fig. 12. The stretcher rests on a bench
# (a stand that touches the object only); the robot walks to its rear end, grasps both rear handles
# (SIL gripper within 12 mm), lifts with the partner, then follows the partner, who walks 0.1 m/s
# from 1 s after the lift, pauses 8-10 s into the carry (Fig. 12's 13-15 s stop) and stops 26 s
# into it (about 2.4 m walked); at 50 s the operator asks for the place: the robot stands, and
# once quasi-static, places the stretcher on the bench and releases it.
name: carry_stretcher
description: "carrying FSM, stretcher (far, front-back, both hands), robot following; the partner pauses 2 s (Fig. 12); place on the bench"
duration: 60.0
controller:
  kind: firmware
  ramp_time: 1.0
  carry:
    case: stretcher
    role: follower
    commands:
      - {t: 2.0, request: start}
      - {t: 50.0, request: place}
object:
  kind: stretcher
  mass: 8.0
  size: [2.0, 0.6, 0.05]
  position: [2.5, 0.0, 0.80]
  handles: {robot_right: [-1.0, -0.3, 0.0], robot_left: [-1.0, 0.3, 0.0], human: [1.0, 0.0, 0.0]}
  grasp: {type: hands, hands: [right, left], by: gripper, capture_distance: 0.012}
  stands:
    - {size: [6.0, 0.2, 0.775], position: [4.5, 0.0, 0.3875]}
human:
  behaviour: leader
  handle: human
  speed: 0.1
  heading: [1.0, 0.0, 0.0]
  start: 1.0
  pauses: [[8.0, 10.0], [26.0, 1000.0]]
  stiffness: 1000
  damping: 60
  angular_stiffness: 0
  angular_damping: 0.5
  cooperate: {lift: 0.05, lift_speed: 0.1}
