# Front wrap (the pipe-in-front case / the spec's "front-wrap box"): a 5 kg flat box hugged to the
# chest, cradled on both forearms (elbows bent past 90 deg so it slides back against the chest),
# the hands pitched up in front of it. Held by contact and friction only: no grasp constraint.
# Load path: forearms (ELBOW_Y links) carry the weight, the chest stops it, the wrists carry ~0.
name: carry_box_front_wrap
description: "posture hold: a 5 kg box hugged to the chest, cradled on the forearms by contact and friction (body grasp)"
duration: 10.0
robot:
  posture:
    R_SHOULDER_P: 0.0
    L_SHOULDER_P: 0.0
    R_SHOULDER_R: 0.0
    L_SHOULDER_R: 0.0
    R_ELBOW_P: -1.65
    L_ELBOW_P: -1.65
    R_ELBOW_Y: 1.57     # forearm twist: the wrist joint below becomes a pitch
    L_ELBOW_Y: -1.57
    R_WRIST_R: -1.3     # hands up in front of the box
    L_WRIST_R: 1.3
object:
  kind: box
  mass: 5.0
  size: [0.11, 0.45, 0.3]
  position: [0.1695, 0.0, 1.228]   # back face 0.5 mm in front of the chest, bottom on the forearms
  grasp: {type: body, time: 1.0}   # held still until 1 s (the arms settle), then released
controller:
  kind: posture_hold   # a plant test: the SIL board's posture PD, not the firmware
