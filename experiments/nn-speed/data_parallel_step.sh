#!/usr/bin/env bash
# hernav's whole autoencoder training step (the default preset at 64², fp32 on oneDNN, bench nn)
# as built, on oneDNN's two threads per primitive, against a binary built with
# results/data-parallel-step.patch (the batch split across two copies of the model, one thread
# each), in alternating rounds; then one thread alone and two one-thread processes side by side:
#   git apply experiments/nn-speed/results/data-parallel-step.patch && make build && cp build/bin/hernav /tmp/hernav-dp
#   git checkout include src && make build
#   experiments/nn-speed/data_parallel_step.sh /tmp/hernav-dp [ROUNDS] > results/NAME.txt
set -euo pipefail
case "${1:-}" in -h | --help | "") sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;; esac
patched=$1
rounds=${2:-3}
[ -x "$patched" ] || { echo "data_parallel_step: $patched is not an executable" >&2; exit 1; }
step() { "$@" | python3 -c "import json,sys;print(json.loads(sys.stdin.read().splitlines()[-1])['ae_train_step_s']['64'])"; }
args=(-q bench nn configs/default.yaml --precision fp32 --conv-library onednn --json)
echo "# experiments/nn-speed/data_parallel_step.sh, $(python3 scripts/cpu_name.py)," \
  "$(nproc) cores, $(date -u +%FT%TZ); seconds per training step"
for r in $(seq "$rounds"); do
  echo "round $r, load $(cut -d' ' -f1 /proc/loadavg): as built, 2 threads $(step build/bin/hernav "${args[@]}" --threads 2);" \
    "split across two copies, 2 threads $(step "$patched" "${args[@]}" --threads 2)"
done
echo "as built, 1 thread: $(step build/bin/hernav "${args[@]}" --threads 1)"
a=$(mktemp) b=$(mktemp)
step build/bin/hernav "${args[@]}" --threads 1 > "$a" &
step build/bin/hernav "${args[@]}" --threads 1 > "$b"
wait
echo "two 1-thread processes side by side: $(cat "$a") and $(cat "$b")"
