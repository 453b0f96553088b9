# Perturbed carry_bucket: the bucket 50 % heavier (9 kg instead of 6 kg: the robot's right wrist
# carries about half of 88 N); everything else as in the base scenario.
name: carry_bucket_heavy
description: "carry_bucket with a 50 % heavier bucket (9 kg)"
base: carry_bucket.yaml
object: {mass: 9.0}
