# The spec's Fig. 8 in closed loop: the firmware walks JVRC-1 as leader at 0.1 m/s with no external
# force (WPG leader, eq. 20-21; whole-body QP; over the SIL board's bus frames), then stops.
# Shows: the CoM measured in the plant against the WPG reference (RMS), the measured ZMP against
# the support polygon, footsteps, zero allocations, no overrun.
name: fig8
description: "firmware: leader walk at 0.1 m/s with no external force, then a stop; CoM against the WPG reference (Fig. 8)"
duration: 14.0
controller:
  kind: firmware
  ramp_time: 1.0
  modes:
    - {t: 0, behaviour: lead, vx: 0.1}
    - {t: 11.0, behaviour: stand}
