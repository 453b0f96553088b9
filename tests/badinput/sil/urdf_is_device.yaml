duration: 2
robot:
  urdf: /dev/urandom
