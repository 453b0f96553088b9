name: arm
joints: [shoulder]
