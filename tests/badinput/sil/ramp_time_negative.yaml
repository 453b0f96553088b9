name: bad
duration: 2.0
controller:
  kind: firmware
  ramp_time: -1
