description: overlay of itself
base: cycle.yaml
