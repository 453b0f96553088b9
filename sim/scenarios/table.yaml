# Table (typical table: 1.2 x 0.7 m top, 0.75 m high, 10 kg; far, front-front): the robot holds one
# short side with both hands (point grasps: forces only), the partner faces it across the table and
# holds the other side 0.1 m in from the edge, with no angular stiffness. The robot's share is then
# m g (x_h - x_c) / (x_h - x_r) plus the lever of the horizontal forces (test_sim_statics).
name: table
description: "posture hold: a 10 kg table held on one short side by both hands, the partner across it (statics)"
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
  kind: table
  mass: 10.0
  handles: {robot_right: [-0.6, -0.24, 0.0], robot_left: [-0.6, 0.24, 0.0], human: [0.5, 0.0, 0.0]}
  grasp: {type: hands, first_hand: point}
human:
  behaviour: hold
  handle: human
  angular_stiffness: 0
  angular_damping: 0.5
controller:
  kind: posture_hold   # a plant test: the SIL board's posture PD, not the firmware
