name: bad
duration: 2.0
controller:
  kind: posture_hold
  tuning: {dcm_gain: 1}
