name: bad
duration: 2.0
controller:
  kind: posture_hold
  gravity_compensation: maybe
