# Fig. 12 set-up (stretcher, robot follower): the partner at the front end LEADS, walking 0.1 m/s
# from 1 s with a pause from 13 to 15 s. Until the walking controller drives the robot (scenarios
# issue: `controller.kind` with the firmware), the posture-holding robot cannot follow: the
# partner's spring stretches, the force it logs rises, and the tip-over guard stops the run with
# status "dragged" (cocarry-sil exit 4) before the robot is pulled over.
name: stretcher_leader
description: "posture hold: the partner leads the stretcher (Fig. 12 profile); the robot cannot follow and the tip-over guard stops the run"
duration: 20.0
robot:
  posture:
    R_SHOULDER_P: 0.0
    L_SHOULDER_P: 0.0
    R_SHOULDER_R: 0.0
    L_SHOULDER_R: 0.0
    R_ELBOW_P: -1.57
    L_ELBOW_P: -1.57
object:
  kind: stretcher
  mass: 8.0
  handles: {robot_right: [-1.0, -0.24, 0.0], robot_left: [-1.0, 0.24, 0.0], human: [1.0, 0.0, 0.0]}
  grasp: {type: hands}
human:
  behaviour: leader
  handle: human
  speed: 0.1
  heading: [1.0, 0.0, 0.0]
  start: 1.0
  pauses: [[13.0, 15.0]]
  stiffness: 1000        # a compliant arm: the pull builds up over seconds, not milliseconds
  damping: 100
guard:
  cop_margin: 0.005
  max_foot_slip: 0.02
controller:
  kind: posture_hold   # a plant test: the SIL board's posture PD, not the firmware
