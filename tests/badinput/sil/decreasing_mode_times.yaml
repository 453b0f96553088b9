name: bad
duration: 2.0
controller:
  kind: firmware
  modes:
    - {t: 2, behaviour: stand}
    - {t: 1, behaviour: stand}
