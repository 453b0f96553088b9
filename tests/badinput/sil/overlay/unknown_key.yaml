description: an overlay with an unknown key
base: ../ok.yaml
guard:
  afterr: 0.3
