duration: 2.0
controller:
  kind: posture_hold
