# Perturbed carry_table: the table 50 % heavier (15 kg instead of 10 kg).
name: carry_table_heavy
description: "carry_table with a 50 % heavier table (15 kg)"
base: carry_table.yaml
object: {mass: 15.0}
