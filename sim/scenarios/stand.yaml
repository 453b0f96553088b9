# JVRC-1 stands still for 10 s under the posture-holding PD (validation: no fall, feet drift
# < 1 mm, ankle F/T sum = robot weight within 1 %), with the gravity-compensating posture hold.
name: stand
description: "posture hold: JVRC-1 stands 10 s (no fall, feet drift < 1 mm, ankle F/T sum = weight)"
duration: 10.0
robot:
  urdf: default
  position: [0.0, 0.0]
  yaw: 0.0
plant:
  solver_iterations: 10
controller:
  kind: posture_hold
  gravity_compensation: true   # static torques of torso, neck and arms (+ wrist loads) as feedforward
