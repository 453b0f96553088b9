duration: 2
object:
  kind: box
  mass: -5
