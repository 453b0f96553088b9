# Perturbed carry_stretcher: the partner pauses earlier and longer (3 s from 5 s into the carry
# instead of 2 s from 8 s) and stops 27 s into it (about the same 2.3 m walked).
name: carry_stretcher_pause
description: "carry_stretcher with a different pause: 3 s from 5 s into the carry"
base: carry_stretcher.yaml
human: {pauses: [[5.0, 8.0], [27.0, 1000.0]]}
