# a body-grasp case the firmware refuses, with its reason (no reaching posture for the shoulder)
name: bad
duration: 2.0
controller:
  kind: firmware
  carry:
    case: pipe_shoulder
object:
  kind: table
  mass: 10.0
  position: [1.6, 0.0, 0.73]
  handles: {robot_right: [-0.56, -0.175, 0.0], robot_left: [-0.56, 0.175, 0.0], human: [0.5, 0.0, 0.0]}
  grasp: {type: hands, hands: [right, left], by: gripper}
