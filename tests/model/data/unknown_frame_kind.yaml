name: arm
urdf: good.urdf
joints: [shoulder, wrist]
frames:
  - {name: Tool, kind: tentacle, link: tool}
