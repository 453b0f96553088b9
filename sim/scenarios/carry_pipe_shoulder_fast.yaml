# Perturbed carry_pipe_shoulder: the pair walks 20 % faster. The robot leads here (the partner
# follows whatever the beam does), so the faster pace is the robot's: 0.12 m/s instead of 0.1 m/s.
# The shoulder case's one perturbation that passes (docs/sim.md "Perturbed variants"): 0.11-0.13 m/s
# pass (0.14 falls); a heavier beam is hit and miss (9-11 kg fall, 12-13 kg pass).
name: carry_pipe_shoulder_fast
description: "carry_pipe_shoulder 20 % faster (the robot leads at 0.12 m/s, the partner follows)"
base: carry_pipe_shoulder.yaml
controller: {carry: {lead_velocity: [0.12, 0.0, 0.0]}}
