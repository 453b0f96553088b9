# Fig. 8 at 0.25 m/s (leader, no external force), then a stop.
name: fig8_fast
description: "firmware: leader walk at 0.25 m/s with no external force, then a stop (Fig. 8, faster)"
duration: 10.0
controller:
  kind: firmware
  ramp_time: 1.0
  modes:
    - {t: 0, behaviour: lead, vx: 0.25}
    - {t: 8.0, behaviour: stand}
