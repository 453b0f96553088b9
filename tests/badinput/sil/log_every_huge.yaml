duration: 2
log:
  every_ticks: 1e300
