duration: 2
robot:
  yaw: 0
  yaw: 1
