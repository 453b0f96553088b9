duration: 2
object:
  kind: sofa
