duration: 2
object:
  kind: stretcher
human:
  behaviour: scripted
  forces:
    - {t0: 2, t1: 1, force: [1, 0, 0]}
