duration: 2
pushes:
  - {t: 1, duration: 0, force: [10, 0, 0]}
