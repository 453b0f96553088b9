duration: 2
object:
  kind: stretcher
human:
  behaviour: leader
  heading: [0, 0, 0]
