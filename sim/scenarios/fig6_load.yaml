# Fig. 6 with the load (see fig6.yaml): as fig6, with 100 N pressing the box down from 2 s. The robot stands holding a 5 kg box in both hands; from 5 s
# the partner pulls the box forward, ramping to 100 N over 8 s. The firmware's WPG leans the CoM
# back against the measured wrist wrench (eq. 7 with the wrench at the CoM: the pull at hand
# height also adds a moment). fig6_load.yaml first adds 200 N of load pressing the box down
# (2-4 s); the posture change under the same pull is then smaller, by the ratio eq. 7 predicts,
# (m g - f_z) / (m g - f_z'). The spec's 150 N / 500 N: 500 N held at arm's length exceeds
# JVRC-1's 100 N m shoulder torque limit (the arms sink and the robot falls), and 150 N makes
# the WPG fall back on recovery plans (docs/app.md).
name: fig6_load
description: "firmware: as fig6 with a load pressing the box down: the CoM leans back less (Fig. 6, eq. 7)"
duration: 16.0
controller:
  kind: firmware
  ramp_time: 1.0
  tuning: {external_forces: true}   # the measured pull in the whole-body dynamics (docs/app.md)
  modes:
    - {t: 0, behaviour: stand, hold: true}
summary:
  baseline: [4.5, 5.0]     # the CoM before the pull (and after the load)
object:
  kind: box
  mass: 5.0
  size: [0.3, 0.7, 0.2]   # as wide as the firmware's carrying posture holds its hands (0.72 m apart)
  handles: {robot_right: [0.0, -0.3594, 0.0], robot_left: [0.0, 0.3594, 0.0], human: [0.15, 0.0, 0.0]}
  grasp: {type: hands, hands: [right, left]}
human:
  behaviour: scripted
  grip: false
  forces:
    - {t0: 2.0, t1: 100.0, force: [0.0, 0.0, -100.0], ramp: 2.0}
    - {t0: 5.0, t1: 100.0, force: [100.0, 0.0, 0.0], ramp: 8.0}
