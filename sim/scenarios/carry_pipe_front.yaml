# Carrying FSM, pipe-in-front case (far, side-side, body grasp: the front wrap), the robot leading.
# A 2.5 m, 0.12 x 0.12 m, 8 kg beam lies across the robot's path on a bench (a stand that touches
# the object only) at chest height; the partner stands at its other end, facing the same way.
# The firmware's FSM walks the robot 1 m to its stance (the forearms of q0 pass under the beam),
# brings the chest (the model's Chest frame, the WBC's third grasp point) to the beam's near face
# and the hands under its far edge, from below (pregrasp, squeeze: the SIL gripper closes when a
# palm is within 12 mm of its handle), lifts the beam 0.05 m with the partner, carries it forward
# (across its length) at 0.1 m/s, places it back on the bench and releases it. Chest and arms
# touch the beam (body-contact links): the forearms cradle it, the chest stops it.
name: carry_pipe_front
description: "Carrying FSM, pipe in front (body grasp, front wrap): chest and forearms hold a beam, the robot leads 2 m, places, releases"
duration: 60.0
controller:
  kind: firmware
  ramp_time: 1.0
  carry:
    case: pipe_front
    role: leader
    lead_velocity: [0.1, 0.0, 0.0]
    carry_distance: 2.5
    hand_targets: pose             # palms up under the edge (position only: the forearms met the beam first)
    commands:
      - {t: 2.0, request: start}
object:
  kind: pipe
  section: square
  mass: 8.0
  size: [2.5, 0.12, 0.12]
  position: [1.16, 0.9, 1.22]      # the beam's x along world +y: the robot's stance at (1.0, 0), facing +x
  rpy: [0.0, 0.0, 1.5707963267948966]
  # the FSM's contact points (frame O = the beam's centre): palms under the far edge, the partner's grip
  handles: {robot_right: [-1.12, -0.04, -0.09], robot_left: [-0.68, -0.04, -0.09], human: [0.9, 0.0, 0.0]}
  grasp: {type: body, hands: [right, left], by: gripper, capture_distance: 0.012}
  stands:
    - {size: [4.5, 1.0, 1.16], position: [3.15, 1.2, 0.58]}
human:
  behaviour: follower
  handle: human
  stiffness: 1000
  damping: 60
  follower_damping: 60
  angular_stiffness: 0
  angular_damping: 0.5
  cooperate: {lift: 0.05, lift_speed: 0.1}
