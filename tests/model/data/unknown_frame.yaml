name: arm
urdf: good.urdf
joints: [shoulder, wrist]
frames:
  - {name: Tool, kind: hand, link: no_such_link}
