name: arm
urdf: good.urdf
joints: [shoulder, elbow]
frames:
  - {name: Tool, kind: hand, link: tool}
