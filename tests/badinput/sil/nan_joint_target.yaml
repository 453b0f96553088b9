name: bad
duration: 2.0
controller:
  kind: posture_hold
  target: {R_KNEE: .nan}
