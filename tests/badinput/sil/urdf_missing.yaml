duration: 2
robot:
  urdf: /nonexistent/robot.urdf
