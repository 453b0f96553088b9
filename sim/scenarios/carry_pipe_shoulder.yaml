# Carrying FSM, pipe-on-the-shoulder case (far, front-back, body grasp), the robot leading, on the
# shoulder alone (variant no_hand: raising the right arm to the beam makes its upper arm meet it,
# docs/sim.md). A 2.5 m, 0.12 x 0.12 m, 8 kg beam lies on a bench (a stand that touches the object
# only) with its bottom at 1.40 m, just above the standing robot's shoulder face (1.398 m) and below
# the face's walking swing; the partner holds its rear end from the start (nothing grips on the
# robot's side to start the partner). The robot starts 0.5 m ahead of the beam's front end, facing
# away from the partner, and walks back 1 m to its stance, crouched 5 cm (approach_crouch: the
# walk would bump the beam otherwise, and the legs keep the reserve the lift needs). The FSM brings
# the shoulder (the model's RightShoulder frame, the WBC's third grasp point and object anchor)
# under the beam (pregrasp), up to its bottom face (squeeze, on position within 1 cm), lifts it with
# the partner by straightening the legs, carries it forward at 0.1 m/s, places it back on the bench
# and releases it (lowers the shoulder), staying crouched under it. The bench is 1.2 m wide: the
# robot veers right while carrying (docs/sim.md).
name: carry_pipe_shoulder
description: "Carrying FSM, pipe on the shoulder (body grasp, no hand): the right shoulder lifts a beam, the robot leads 2 m, places, releases"
duration: 75.0
robot:
  position: [2.0, 0.0]             # 0.5 m ahead of the beam's front end, facing +x
controller:
  kind: firmware
  ramp_time: 1.0
  carry:
    case: pipe_shoulder
    variant: no_hand
    role: leader
    lead_velocity: [0.1, 0.0, 0.0]
    carry_distance: 2.5
    approach_crouch: 0.05
    commands:
      - {t: 2.0, request: start}
object:
  kind: pipe
  section: square
  mass: 8.0
  size: [2.5, 0.12, 0.12]
  position: [0.25, -0.2, 1.46]     # the beam's x along world -x: the robot's stance at (1.0, 0), facing +x
  rpy: [0.0, 0.0, 3.141592653589793]
  handles: {human: [1.0, 0.0, 0.0]}  # the partner's grip, 0.25 m from the rear end
  grasp: {type: body}
  stands:
    - {size: [5.5, 1.2, 1.40], position: [1.55, -0.4, 0.70]}
human:
  behaviour: follower
  handle: human
  stiffness: 1000
  damping: 60
  follower_damping: 60
  angular_stiffness: 0
  angular_damping: 0.5
  cooperate: {lift: 0.05, lift_speed: 0.1, grip_time: 0.0}   # grips from the start
