# JVRC-1 whole-body model for the firmware (default robot). Paths are relative to this file.
# Model order of the 32 body joints = URDF order without the 12 finger joints; the fingers are
# locked (merged into the wrist link at their lock value, 0 = open) - a hand is one grasp command.
name: jvrc1
urdf: ../../../shared/models/jvrc1/urdf/jvrc1.urdf
rsdf:
  - ../../../shared/models/jvrc1/rsdf/jvrc1/R_ANKLE_P_S.rsdf
  - ../../../shared/models/jvrc1/rsdf/jvrc1/L_ANKLE_P_S.rsdf
  - ../../../shared/models/jvrc1/rsdf/jvrc1/r_wrist.rsdf
  - ../../../shared/models/jvrc1/rsdf/jvrc1/l_wrist.rsdf
joints: [R_HIP_P, R_HIP_R, R_HIP_Y, R_KNEE, R_ANKLE_R, R_ANKLE_P,
         L_HIP_P, L_HIP_R, L_HIP_Y, L_KNEE, L_ANKLE_R, L_ANKLE_P,
         WAIST_Y, WAIST_P, WAIST_R,
         NECK_Y, NECK_R, NECK_P,
         R_SHOULDER_P, R_SHOULDER_R, R_SHOULDER_Y, R_ELBOW_P, R_ELBOW_Y, R_WRIST_R, R_WRIST_Y,
         L_SHOULDER_P, L_SHOULDER_R, L_SHOULDER_Y, L_ELBOW_P, L_ELBOW_Y, L_WRIST_R, L_WRIST_Y]
locked: {}   # every other moving joint is locked at 0 [rad]
frames:
  - {name: RightFootForceSensor, kind: force_sensor, link: rfsensor}
  - {name: LeftFootForceSensor, kind: force_sensor, link: lfsensor}
  - {name: RightWristForceSensor, kind: force_sensor, link: rhsensor}
  - {name: LeftWristForceSensor, kind: force_sensor, link: lhsensor}
  - {name: Accelerometer, kind: imu, link: gsensor}
  - {name: Gyrometer, kind: imu, link: gyrometer}
  - {name: RightFoot, kind: foot, surface: RightFoot}      # sole centre, z out of the sole
  - {name: LeftFoot, kind: foot, surface: LeftFoot}
  - {name: RightHand, kind: hand, link: r_wrist}
  - {name: LeftHand, kind: hand, link: l_wrist}
  - {name: RightGrasp, kind: grasp, surface: RightGripper}
  - {name: LeftGrasp, kind: grasp, surface: LeftGripper}
  # Body grasp points (spec Sect. 4.3.3: contact points without a force sensor), on the faces of
  # the links' collision boxes (bounding boxes of convex/jvrc1/*-ch.txt, the plant's shapes);
  # z is the contact normal from the object into the body.
  - {name: Chest, kind: grasp, link: WAIST_R_S, xyz: [0.1145, 0.0, 0.20], rpy: [0, -1.5707963267948966, 0]}          # front face, mid-chest
  - {name: RightShoulder, kind: grasp, link: R_SHOULDER_P_S, xyz: [0.0, 0.02, 0.0575], rpy: [3.141592653589793, 0, 0]}  # top face
  - {name: RightUpperArm, kind: grasp, link: R_SHOULDER_Y_S, xyz: [-0.011, 0.041, -0.16], rpy: [1.5707963267948966, 0, 0]}  # inner face (towards the torso), mid-length
