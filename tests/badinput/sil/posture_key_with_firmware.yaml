name: bad
duration: 2.0
controller:
  kind: firmware
  target: {R_KNEE: 0.5}
