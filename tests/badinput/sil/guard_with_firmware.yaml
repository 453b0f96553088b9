name: bad
duration: 2.0
controller:
  kind: firmware
guard:
  cop_margin: 0.01
