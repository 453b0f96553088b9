# Perturbed carry_pipe_front: the pair walks 20 % faster. The robot leads here (the partner follows
# whatever the beam does), so the faster pace is the robot's: 0.12 m/s instead of 0.1 m/s.
# Does not pass (docs/sim.md "Perturbed variants"): the plant's heading veers left twice as fast as
# at 0.1 m/s, the MPC fails twice, the robot side-steps along the beam and the FSM reads
# partner_let_go 21 s into the carry. Registered only as a disabled test.
name: carry_pipe_front_fast
description: "carry_pipe_front 20 % faster (the robot leads at 0.12 m/s, the partner follows)"
base: carry_pipe_front.yaml
controller: {carry: {lead_velocity: [0.12, 0.0, 0.0]}}
