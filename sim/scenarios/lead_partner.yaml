# The robot leads: it walks 0.1 m/s for 3 m holding a 5 kg box whose far end the simulated partner
# holds as a compliant follower (it walks where the box pulls it). The partner's arm is compliant,
# 250 N/m and 40 N s/m (a human arm: 100-1000 N/m): at hand height h ~ 0.95 m a sideways spring
# stiffer than m g / h ~ 650 N/m pushes the ZMP off the stance foot as the gait sways the box
# (docs/wpg.md "Follower in closed loop"); at 1000 N/m the robot fell sideways at about 7 s.
name: lead_partner
description: "firmware: the robot leads a 5 kg box 0.1 m/s for 3 m; the partner follows with a compliant arm"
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
  stiffness: 250
  damping: 40
  follower_damping: 60
