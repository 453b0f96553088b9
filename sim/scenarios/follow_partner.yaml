# The robot follows: the simulated partner holds the far end of a 5 kg box (compliant arm, about
# half the weight) and walks 0.1 m/s for 3 m (1 s .. 31 s), pauses 2 s, walks on. The firmware
# holds the box (holding subtasks, eq. 49-50) and walks with its follower WPG (impedance on the
# wrench its wrist F/T sensors measure, eq. 17-19). Shows: the interaction force (max, mean), the
# distance kept, the robot's travel, the stop during the pause.
name: follow_partner
duration: 38.0
controller:
  kind: firmware
  ramp_time: 1.0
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
  stiffness: 1000        # a compliant arm (100-1000 N/m per hand, SCENARIOS.md)
  damping: 60
