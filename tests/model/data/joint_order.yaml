name: arm
urdf: good.urdf
joints: [wrist, shoulder]
frames:
  - {name: Tool, kind: hand, link: tool}
