name: arm
urdf: ok.urdf
joints: [shoulder, wrist]
frames:
  - {name: Tool, kind: hand, link: tool, xyz: [0, .inf, 0]}
