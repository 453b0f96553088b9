duration: 2
robot:
  posture: {R_KNEE: 100}
