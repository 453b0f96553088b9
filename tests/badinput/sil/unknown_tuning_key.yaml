name: bad
duration: 2.0
controller:
  kind: firmware
  tuning: {dcm_gian: 1}
