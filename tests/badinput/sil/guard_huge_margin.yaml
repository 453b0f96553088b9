name: bad
duration: 2.0
controller:
  kind: posture_hold
guard:
  cop_margin: 1e300
