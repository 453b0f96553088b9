# Perturbed carry_stretcher: the stretcher 50 % heavier (12 kg instead of 8 kg: the robot's wrists
# carry about 59 N instead of 39 N); everything else as in the base scenario.
name: carry_stretcher_heavy
description: "carry_stretcher with a 50 % heavier stretcher (12 kg)"
base: carry_stretcher.yaml
object: {mass: 12.0}
