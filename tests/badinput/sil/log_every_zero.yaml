duration: 2
log:
  every_ticks: 0
