duration: 2
pushes:
  - {t: 1, duration: 0.1, force: [1e300, 0, 0]}
