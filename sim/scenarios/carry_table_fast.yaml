# Perturbed carry_table: the pair walks 20 % faster. The robot leads here (the partner follows
# whatever the table does), so the faster pace is the robot's: 0.12 m/s instead of 0.1 m/s.
name: carry_table_fast
description: "carry_table 20 % faster (the robot leads at 0.12 m/s, the partner follows)"
base: carry_table.yaml
controller: {carry: {lead_velocity: [0.12, 0.0, 0.0]}}
