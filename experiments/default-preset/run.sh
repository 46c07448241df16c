#!/usr/bin/env bash
# The default pipeline (make demo's four stages on configs/default.yaml) in run folder RUN with
# seed SEED, each stage timed, then evaluated on 500 greedy episodes; adds the run's row to
# results.json beside this script (summarise.py). Run it on an otherwise idle machine.
#   experiments/default-preset/run.sh RUN [SEED] [--set key=value ...]
set -euo pipefail
run=${1:?usage: experiments/default-preset/run.sh RUN [SEED] [--set key=value ...]}
seed=${2:-1}
shift $(( $# < 2 ? $# : 2 ))
here=$(dirname "$0")
hernav=${HERNAV_BINARY:-build/bin/hernav}
config=configs/default.yaml
timings=()
for stage in collect train-ae train; do
  extra=(); [ "$stage" = collect ] && extra=(--force)
  began=$(date +%s%N)
  "$hernav" "$stage" "$config" --run-dir "$run" --set seed="$seed" "$@" "${extra[@]}"
  timings+=("$stage=$(( ($(date +%s%N) - began) / 1000000 ))e-3")
done
began=$(date +%s%N)
"$hernav" eval "$config" --run-dir "$run" --set seed="$seed" "$@" --episodes 500 --json > "$run/eval-500.json"
timings+=("eval=$(( ($(date +%s%N) - began) / 1000000 ))e-3")
python3 "$here/summarise.py" "$run" "${timings[@]}"
