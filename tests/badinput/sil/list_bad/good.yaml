description: a scenario with a good line
duration: 2.0
controller:
  kind: posture_hold
