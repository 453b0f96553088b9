# Pipe on the shoulder (the pipe-on-the-shoulder case): a 2.5 x 0.12 x 0.12 m, 8 kg beam rests on the
# right shoulder (flat top of the R_SHOULDER_P link), the partner behind holds its rear end
# (1.2 m behind the centre) like a hinge (no angular stiffness). Held by contact and friction; the
# right hand does not steady it (see docs/sim.md). Statics: shoulder 0.78 m g, partner 0.22 m g.
name: pipe_shoulder
description: "posture hold: an 8 kg beam resting on the right shoulder, the partner holds its rear end (body grasp statics)"
duration: 10.0
object:
  kind: pipe
  section: square
  mass: 8.0
  size: [2.5, 0.12, 0.12]
  position: [-0.4, -0.22, 1.4675]  # centre 0.4 m behind the shoulder, bottom 1.5 mm above it
  grasp: {type: body, time: 1.0}
human:
  behaviour: hold
  handle: human                    # pipe frame (-1.2, 0, 0)
  angular_stiffness: 0
  angular_damping: 0.5
controller:
  kind: posture_hold   # a plant test: the SIL board's posture PD, not the firmware
