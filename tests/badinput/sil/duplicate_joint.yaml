name: bad
duration: 2.0
controller:
  kind: posture_hold
  target: {R_KNEE: 0.1, R_KNEE: 0.2}
