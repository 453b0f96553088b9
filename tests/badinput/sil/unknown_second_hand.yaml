duration: 2
object:
  kind: box
  grasp:
    second_hand: glue
