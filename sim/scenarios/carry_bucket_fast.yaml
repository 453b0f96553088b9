# Perturbed carry_bucket: the partner walks 20 % faster (0.12 m/s; about 3.1 m by its stop 27 s
# into the carry); everything else as in the base scenario.
# Does not pass (docs/sim.md "Perturbed variants"): 15 s into the carry the WPG's MPC fails
# (recovery stop), the robot stands while its CoM runs off the right sole across its heading, the
# FSM reads partner_let_go and the robot falls. Registered only as a disabled test.
name: carry_bucket_fast
description: "carry_bucket with the partner 20 % faster (0.12 m/s)"
base: carry_bucket.yaml
human: {speed: 0.12}
