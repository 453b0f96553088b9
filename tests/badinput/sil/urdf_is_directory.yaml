duration: 2
robot:
  urdf: /
