name: bad
duration: 2.0
controller:
  kind: firmware
  tuning: {zmp_gain: -1}
