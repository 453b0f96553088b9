duration: 2
object:
  kind: box
  size: [0.3, 0, 0.3]
