# Fig. 6 set-up (standing case) scaled to what a posture hold survives: the partner pulls the box
# the robot holds forward with 30 N from 2 s and adds a 30 N downward load from 6 s. The spec's
# 150 N needs the firmware's leaning/stabiliser: eq. 7 asks for a static CoM offset of
# c_z f_x / (m g) = 0.8 * 150 / 612 = 0.2 m, beyond the feet of a rigid posture (it falls: exit 1).
# Set force: [150.0, 0.0, 0.0] once the real controller drives the robot.
name: pull
description: "posture hold: the partner pulls the held box with 30 N and loads it 30 N down (Fig. 6 set-up a rigid posture survives)"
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
  grasp: {type: hands}
human:
  behaviour: scripted
  grip: false
  forces:
    - {t0: 2.0, t1: 100.0, force: [30.0, 0.0, 0.0], ramp: 1.0}
    - {t0: 6.0, t1: 100.0, force: [0.0, 0.0, -30.0], ramp: 1.0}
controller:
  kind: posture_hold   # a plant test: the SIL board's posture PD, not the firmware
