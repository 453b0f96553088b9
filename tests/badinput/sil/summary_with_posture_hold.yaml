name: bad
duration: 2.0
controller:
  kind: posture_hold
summary:
  baseline: [0.5, 1.0]
