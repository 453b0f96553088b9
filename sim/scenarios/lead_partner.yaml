# The robot leads: it walks 0.1 m/s for 3 m holding a 5 kg box whose far end the simulated partner
# holds as a compliant follower (it walks where the box pulls it).
name: lead_partner
duration: 34.0
controller:
  kind: firmware
  ramp_time: 1.0
  modes:
    - {t: 0, behaviour: lead, hold: true, vx: 0.1}
    - {t: 31.0, behaviour: stand, hold: true}
object:
  kind: box
  mass: 5.0
  size: [0.3, 0.7, 0.2]
  handles: {robot_right: [0.0, -0.3594, 0.0], robot_left: [0.0, 0.3594, 0.0], human: [0.15, 0.0, 0.0]}
  grasp: {type: hands, hands: [right, left]}
human:
  behaviour: follower
  handle: human
  stiffness: 1000
  damping: 60
  follower_damping: 60
