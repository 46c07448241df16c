#!/bin/bash
# Same-minute comparison of `hernav bench nn` with ../shared/tools/torch_reference.py (see docs/nn.md).
# Usage: scripts/bench_nn_vs_torch.sh [rounds] [python with torch] [hernav binary]
set -u
rounds=${1:-3}
python=${2:-/tmp/ref/bin/python}
hernav=${3:-build/bin/hernav}
reference=$(dirname "$0")/../../shared/tools/torch_reference.py
for round in $(seq "$rounds"); do
  echo "=== round $round $(date -u +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg)"
  for r in 64 128 256; do
    echo "--- res $r $(date -u +%H:%M:%S) load $(cut -d' ' -f1 /proc/loadavg)"
    "$python" "$reference" ae --res "$r" --threads 2 2>/dev/null
    "$hernav" -q bench nn --res "$r" --threads 2 --json
  done
  echo "--- drqn $(date -u +%H:%M:%S) load $(cut -d' ' -f1 /proc/loadavg)"
  "$python" "$reference" drqn --threads 2 2>/dev/null
  "$hernav" -q bench nn --res 64 --iters 1 --threads 2 --json
done
