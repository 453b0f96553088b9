duration: 2
plant:
  latency_ticks: 2.5
