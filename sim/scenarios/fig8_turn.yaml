# Fig. 8 with a turn: leader at 0.1 m/s turning at 0.1 rad/s (about 0.8 rad over the walk), then a stop.
name: fig8_turn
description: "firmware: leader walk at 0.1 m/s turning at 0.1 rad/s, then a stop (Fig. 8 with a turn)"
duration: 12.0
controller:
  kind: firmware
  ramp_time: 1.0
  modes:
    - {t: 0, behaviour: lead, vx: 0.1, yaw_rate: 0.1}
    - {t: 10.0, behaviour: stand}
