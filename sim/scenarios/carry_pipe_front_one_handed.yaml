# Carrying FSM, the front wrap one-handed (the spec's Fig. 7): carry_pipe_front with the right hand
# alone under the beam's far edge (variant one_handed), the chest and forearms as in the base.
# The partner's arm gives way sideways and along the walk (150 N/m, 30 N s/m horizontally; 1000 N/m,
# 60 N s/m vertically, as in carry_bucket): with the base's 1000 N/m horizontally the beam's end
# sank onto the bench's edge 8.5 s into the carry and the FSM read partner_let_go (docs/sim.md).
# Does not pass yet: every state in order, carried 2.4 m, but the beam rises 0.021 m, under the pass
# mark of half the case's 0.05 m lift (the lone hand sags 1.5 cm under the firmware's). Registered
# only as a disabled test.
name: carry_pipe_front_one_handed
description: "carry_pipe_front one-handed (right hand under the far edge), the partner's arm compliant horizontally"
base: carry_pipe_front.yaml
controller: {carry: {variant: one_handed}}
object: {grasp: {type: body, hands: [right], by: gripper, capture_distance: 0.012}}
human: {horizontal_stiffness: 150, horizontal_damping: 30}
