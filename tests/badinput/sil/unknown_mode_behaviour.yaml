name: bad
duration: 2.0
controller:
  kind: firmware
  modes:
    - {t: 0, behaviour: dance}
