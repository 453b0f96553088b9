duration: 2
plant:
  noise:
    seed: -1
