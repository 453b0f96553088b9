# Perturbed carry_stretcher: the partner walks 20 % faster (0.12 m/s; about 2.8 m by its stop).
# Does not pass (docs/sim.md "Perturbed variants"): the follower's stop before the place tips the
# robot onto its closing (right) foot for 1.1 s; the unloaded left ankle's rejected samples then
# count as a lost joint, a sensor fault, 0.5 s into the place. Registered only as a disabled test.
name: carry_stretcher_fast
description: "carry_stretcher with the partner 20 % faster (0.12 m/s)"
base: carry_stretcher.yaml
human: {speed: 0.12}
