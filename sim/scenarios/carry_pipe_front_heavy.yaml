# Perturbed carry_pipe_front: the beam 50 % heavier (12 kg instead of 8 kg); everything else as in
# the base scenario.
# Does not pass (docs/sim.md "Perturbed variants"): the FSM completes every state, but the beam
# rises 0.019 m, under the pass mark of half the case's 0.05 m lift (the arms sag under the load
# and the beam pivots on the forearms). Registered only as a disabled test.
name: carry_pipe_front_heavy
description: "carry_pipe_front with a 50 % heavier beam (12 kg)"
base: carry_pipe_front.yaml
object: {mass: 12.0}
