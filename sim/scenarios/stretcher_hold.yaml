# Stretcher (typical stretcher: 2.0 x 0.6 m, 8 kg) held at its -x end by both hands, the partner holds
# the +x end (hold). The firmware's Fig. 12 case replaces "hold" by a leader with
# speed: 0.1, pauses: [[13, 15]] once the walking controller drives the robot.
name: stretcher_hold
description: "posture hold: a stretcher held at its rear end by both hands, the partner holds the front (hold)"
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
  kind: stretcher
  mass: 8.0
  # handles moved to the width of JVRC-1's hands (the stretcher's rails are 0.6 m apart)
  handles: {robot_right: [-1.0, -0.24, 0.0], robot_left: [-1.0, 0.24, 0.0], human: [1.0, 0.0, 0.0]}
  grasp: {type: hands}
human:
  behaviour: hold
controller:
  kind: posture_hold   # a plant test: the SIL board's posture PD, not the firmware
