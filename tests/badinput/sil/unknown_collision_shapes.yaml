duration: 2
plant:
  collision_shapes: spheres
