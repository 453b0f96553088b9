name: bad
duration: 2.0
controller:
  kind: posture_hold
guard:
  after: 0.2
