# Perturbed carry_stretcher: the partner walks 20 % faster (0.12 m/s; about 2.8 m by its stop).
name: carry_stretcher_fast
description: "carry_stretcher with the partner 20 % faster (0.12 m/s)"
base: carry_stretcher.yaml
human: {speed: 0.12}
