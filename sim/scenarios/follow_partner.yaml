# The robot follows: the simulated partner holds the far end of a 5 kg box (compliant arm) and
# walks 0.1 m/s for 3 m (2 s .. 32 s), pauses 2 s, walks on. The firmware holds the box (holding
# subtasks, eq. 49-50) and walks with its follower WPG (impedance on the wrench its wrist F/T
# sensors measure, eq. 17-19; the predicted wrench is the mean of the last gait cycle). Shows:
# the interaction force (max, mean), the distance kept, the robot's travel, the stop during the
# pause. Choices (docs/wpg.md "Follower in closed loop"):
# - partner arm 250 N/m, 40 N s/m (a human arm: 100-1000 N/m, 20-60 N s/m): the arm acts at hand
#   height h ~ 0.95 m; above m g / h ~ 650 N/m a sideways spring there pushes the ZMP away from the
#   stance foot faster than the CoM sway brings it in, and the robot cannot shift its weight to
#   step. At 1000 N/m the robot fell at 8 s in every variant; 300-600 N/m fell too.
# - follower B = 100 N s/m: 10 N of pull at 0.1 m/s, and a (B + d) / k = 0.56 s time constant for
#   the stop when the partner stops.
name: follow_partner
description: "firmware: the partner leads a 5 kg box 0.1 m/s for 3 m with a 2 s pause; the robot follows by its wrist F/T"
duration: 38.0
controller:
  kind: firmware
  ramp_time: 1.0
  tuning: {follower_damping: 100}
  modes:
    - {t: 0, behaviour: follow, hold: true}
object:
  kind: box
  mass: 5.0
  size: [0.3, 0.7, 0.2]   # as wide as the firmware's carrying posture holds its hands (0.72 m apart)
  handles: {robot_right: [0.0, -0.3594, 0.0], robot_left: [0.0, 0.3594, 0.0], human: [0.15, 0.0, 0.0]}
  grasp: {type: hands, hands: [right, left]}
human:
  behaviour: leader
  handle: human
  speed: 0.1
  heading: [1.0, 0.0, 0.0]
  start: 2.0
  pauses: [[32.0, 34.0]]
  stiffness: 250         # a compliant arm (100-1000 N/m; see above)
  damping: 40
