duration: 2.0
robot:
  posture: {R_KNEE: .NaN}
