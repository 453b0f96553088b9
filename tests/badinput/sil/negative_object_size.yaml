duration: 2
object:
  kind: box
  size: [-0.3, 0.4, 0.3]
