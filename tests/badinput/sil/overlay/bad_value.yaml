description: an overlay with a bad value
base: ../ok.yaml
duration: -5
