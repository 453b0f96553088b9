duration: 2
plant:
  solver_iterations: 1e12
