duration: 2
robot:
  position: [1e9, 0]
