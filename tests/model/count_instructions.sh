#!/usr/bin/env bash
# Instructions per call of each bench_model kernel, exactly, with callgrind: the difference of
# two runs (2N and N calls) divided by N removes start-up and set-up costs.
#   tests/model/count_instructions.sh build/host/tests/model/bench_model
set -euo pipefail
bin=${1:?path to bench_model}
n=${2:-1000}
ir() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" count "$1" "$2" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
printf "%-22s %s\n" kernel instructions/call
for k in fk_q fk_qva joint_jacobians com_vel com_jacobian crba rnea nle gravity fk_all_frames frame_jacobian_foot frame_bias_acc_foot; do
  a=$(ir "$k" "$n")
  b=$(ir "$k" $((2 * n)))
  printf "%-22s %d\n" "$k" $(((b - a) / n))
done
