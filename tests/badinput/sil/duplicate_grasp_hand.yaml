duration: 2
object:
  kind: box
  grasp:
    hands: [right, right]
