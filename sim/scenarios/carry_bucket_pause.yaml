# Perturbed carry_bucket: the partner pauses 2 s, 8-10 s into the carry (Fig. 12's stop; the base
# walks without a pause), and stops 27 s into it as in the base (about 2.4 m walked).
name: carry_bucket_pause
description: "carry_bucket with a pause: the partner stops 2 s from 8 s into the carry"
base: carry_bucket.yaml
human: {pauses: [[8.0, 10.0], [27.0, 1000.0]]}
