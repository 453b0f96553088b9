name: arm
urdf: ok.urdf
joints: [shoulder]
locked: {wrist: .nan}
