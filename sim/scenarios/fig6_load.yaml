# Fig. 6 with the load: as fig6.yaml, and the partner also presses the box down with 450 N (with the
# 5 kg box, about 500 N of load in the hands); the robot stands holding a 5 kg box in both hands while the
# partner pulls the box forward with 150 N (ramped over 3 s from 2 s). The firmware's WPG leans
# the CoM against the measured wrist wrench (eq. 7: c_z f_x / (m g - f_z), about 0.19 m).
# fig6_load.yaml adds about 500 N of load pressing down; its posture change is smaller by the
# ratio eq. 7 predicts, (m g - f_z) / (m g - f_z').
name: fig6_load
duration: 10.0
controller:
  kind: firmware
  ramp_time: 1.0
  modes:
    - {t: 0, behaviour: stand, hold: true}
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
    - {t0: 2.0, t1: 100.0, force: [150.0, 0.0, 0.0], ramp: 3.0}
    - {t0: 2.0, t1: 100.0, force: [0.0, 0.0, -450.0], ramp: 3.0}
