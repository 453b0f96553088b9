duration: 2
controller:
  kind: autopilot
