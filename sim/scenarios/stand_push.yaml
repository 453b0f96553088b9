# Closed loop (firmware in the loop): JVRC-1 stands 10 s under the firmware (fw/app under the
# cyclic executive, over the SIL board's bus frames), then a 15 N s push at the pelvis
# (150 N for 0.1 s, forward) at 6 s. Shows: no fall, no step, CoM drift, the measured ZMP inside
# the support polygon, zero allocations after initialisation.
name: stand_push
description: "firmware: stands 10 s, a 150 N push at the pelvis for 0.1 s at 6 s; no fall, no step"
duration: 10.0
controller:
  kind: firmware
  ramp_time: 1.0
  modes:
    - {t: 0, behaviour: stand}
pushes:
  - {t: 6.0, duration: 0.1, force: [150.0, 0.0, 0.0]}
