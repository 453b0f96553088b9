duration: 2
object:
  kind: stretcher
human:
  stiffness: .nan
