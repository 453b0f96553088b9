duration: 2
object:
  kind: pipe
  section: hexagonal
