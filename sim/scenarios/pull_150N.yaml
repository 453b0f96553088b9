# Fig. 6 (standing case): the partner pulls the box the robot holds with 150 N forward from 2 s,
# then adds a 100 N downward load from 6 s (posture hold only: no stabiliser yet).
name: pull_150N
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
    - {t0: 2.0, t1: 100.0, force: [150.0, 0.0, 0.0], ramp: 1.0}
    - {t0: 6.0, t1: 100.0, force: [0.0, 0.0, -100.0], ramp: 1.0}
