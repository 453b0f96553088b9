# Valid keys, unstable physics: a 1 g box welded to the hands, on a 1e6 N/m undamped partner spring
# (k dt^2 / m = 1e3 at the plant's 1 ms step, far past an explicit spring's stability limit of 4):
# the plant state turns non-finite. The run must end with exit status 6, never 0 or 'fell: false'.
name: diverging_partner_spring
duration: 2.0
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
  mass: 0.001
  size: [0.3, 0.4, 0.3]
  grasp:
    type: hands
    hands: [right, left]
    time: 0.0
human:
  behaviour: follower
  handle: human
  stiffness: 1000000
  damping: 0
  follower_damping: 60
controller:
  kind: posture_hold   # a plant test: the SIL board's posture PD, not the firmware
