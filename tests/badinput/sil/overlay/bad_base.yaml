description: an overlay of a broken base
base: ../negative_mass.yaml
