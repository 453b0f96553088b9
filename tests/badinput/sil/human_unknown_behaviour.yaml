duration: 2
object:
  kind: stretcher
human:
  behaviour: wander
