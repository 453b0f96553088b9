duration: 2
object:
  kind: box
  handles: {robot_right: [0, .nan, 0]}
