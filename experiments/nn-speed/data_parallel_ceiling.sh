#!/usr/bin/env bash
# Would the autoencoder's convolutions run faster on 2 cores as two half batches, each on one
# thread, than as one batch on oneDNN's two threads? Builds dnnl_ceiling.cpp against Debian's
# oneDNN and, in alternating rounds per network, times the batch of 32 with OMP_NUM_THREADS=2,
# then two processes at once, each a batch of 16 with OMP_NUM_THREADS=1 (the slower of the two
# is what a data-parallel step would wait for):
#   experiments/nn-speed/data_parallel_ceiling.sh [ROUNDS] > results/NAME.txt
set -euo pipefail
case "${1:-}" in -h | --help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
rounds=${1:-3}
here=$(cd "$(dirname "$0")" && pwd)
binary=$(mktemp -d)/dnnl_ceiling
g++ -O2 -std=c++17 "$here/dnnl_ceiling.cpp" -o "$binary" -ldnnl
model=$(python3 "$here/../../scripts/cpu_name.py")
echo "# experiments/nn-speed/data_parallel_ceiling.sh $rounds, $model, $(nproc) cores, $(date -u +%FT%TZ)"
total() { grep "three passes" "$1" | sed 's/.*three passes: \([0-9.]*\) s.*/\1/'; }
for r in $(seq "$rounds"); do
  for net in thesis default; do
    OMP_NUM_THREADS=2 "$binary" "$net" 64 32 > "$binary.whole"
    OMP_NUM_THREADS=1 "$binary" "$net" 64 16 > "$binary.a" &
    OMP_NUM_THREADS=1 "$binary" "$net" 64 16 > "$binary.b"
    wait
    echo "round $r, $net, load $(cut -d' ' -f1 /proc/loadavg): batch 32 on 2 threads $(total "$binary.whole") s;" \
      "two batches of 16 on 1 thread each, side by side: $(total "$binary.a") s and $(total "$binary.b") s"
  done
done
