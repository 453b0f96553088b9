name: arm
urdf: .
