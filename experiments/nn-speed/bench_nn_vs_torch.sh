#!/bin/bash
# Same-minute comparison of `hernav bench nn` with torch_reference.py, the PyTorch reference beside this
# script (experiments/nn-speed/README.md).
# Usage: experiments/nn-speed/bench_nn_vs_torch.sh [rounds] [python with torch] [hernav binary] [fp32|bf16]
# With bf16, hernav runs --precision bf16 beside PyTorch's bf16 autocast (--bf16) for the
# autoencoder; the DRQN update is compared with PyTorch fp32 either way (issue 14's yardstick).
set -u
rounds=${1:-3}
python=${2:-/tmp/ref/bin/python}
hernav=${3:-build/bin/hernav}
precision=${4:-fp32}
reference=$(dirname "$0")/torch_reference.py
torch_flags=()
[ "$precision" = bf16 ] && torch_flags=(--bf16)
for round in $(seq "$rounds"); do
  echo "=== round $round $(date -u +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg)"
  for r in 64 128 256; do
    echo "--- res $r $(date -u +%H:%M:%S) load $(cut -d' ' -f1 /proc/loadavg)"
    "$python" "$reference" ae --res "$r" --threads 2 ${torch_flags[@]+"${torch_flags[@]}"} 2>/dev/null
    "$hernav" -q bench nn --res "$r" --threads 2 --precision "$precision" --json
  done
  echo "--- drqn $(date -u +%H:%M:%S) load $(cut -d' ' -f1 /proc/loadavg)"
  "$python" "$reference" drqn --threads 2 2>/dev/null
  "$hernav" -q bench nn --res 64 --iters 1 --threads 2 --precision "$precision" --json
done
