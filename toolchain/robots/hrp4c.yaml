# HRP-4C: the second model, proving the pipeline is not JVRC-1-specific. All 42 joints (face joints
# included) in URDF depth-first order. Its inertia data is invalid (zero-mass eye/face links, one
# link violating the triangle inequality): the compiler refuses it unless run with
# --repair-inertia (see docs/model.md), which the build does explicitly for this robot.
name: hrp4c
urdf: ../../../shared/models/hrp4c/HRP4Cmain.urdf
frames:
  - {name: RightFoot, kind: foot, link: R_ANKLE_R_LINK}
  - {name: LeftFoot, kind: foot, link: L_ANKLE_R_LINK}
  - {name: RightHand, kind: hand, link: R_WRIST_R_LINK}
  - {name: LeftHand, kind: hand, link: L_WRIST_R_LINK}
  - {name: Imu, kind: imu, link: BODY}
