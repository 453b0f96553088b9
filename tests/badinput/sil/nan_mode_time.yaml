name: bad
duration: 2.0
controller:
  kind: firmware
  modes:
    - {t: .nan, behaviour: stand}
