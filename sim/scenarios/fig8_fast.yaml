# Fig. 8 at 0.25 m/s (leader, no external force), then a stop.
name: fig8_fast
duration: 10.0
controller:
  kind: firmware
  ramp_time: 1.0
  modes:
    - {t: 0, behaviour: lead, vx: 0.25}
    - {t: 8.0, behaviour: stand}
