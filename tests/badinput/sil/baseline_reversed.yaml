name: bad
duration: 2.0
controller:
  kind: firmware
summary:
  baseline: [1.0, 0.5]
