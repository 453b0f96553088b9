# Bending: the posture controller lowers the pelvis and pitches the torso forward with the arms
# reaching down (benchmark case "bending").
name: bend
description: "posture hold: the pelvis lowers and the torso pitches forward, arms reaching down (benchmark: bending)"
duration: 10.0
controller:
  kind: posture_hold
  start: 0.5
  ramp: 3.0
  target:
    R_HIP_P: -0.8
    L_HIP_P: -0.8
    R_KNEE: 1.2
    L_KNEE: 1.2
    R_ANKLE_P: -0.55
    L_ANKLE_P: -0.55
    WAIST_P: 0.4
    R_SHOULDER_P: -0.6
    L_SHOULDER_P: -0.6
plant:
  solver_iterations: 50   # warm-started: feet creep 0.004 mm (the default 10 iterations: 0.06 mm; cold 20: 2 mm)
