duration: 2
robot:
  position: [0, 0, 0]
