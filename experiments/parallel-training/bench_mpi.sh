#!/usr/bin/env bash
# Episodes/s of the training loop with 1 MPI rank and with 2, one thread per rank, back to back:
#   experiments/parallel-training/bench_mpi.sh [hernav binary] [config.yaml] [extra hernav options...]
# Paths are relative to the repository root. Prints both JSON lines and the ratio. With 2 ranks,
# `hernav bench drqn` reports the episodes of both ranks per second (timed on rank 0 between
# barriers). README.md beside this script has the figures.
set -euo pipefail
cd "$(dirname "$0")/../.."
hernav=${1:-build/bin/hernav}
config=${2:-configs/default.yaml}
shift $(( $# > 2 ? 2 : $# )) || true
command -v mpirun > /dev/null || { echo "bench_mpi.sh: mpirun not found (apt-get install openmpi-bin)" >&2; exit 1; }
root=()
[ "$(id -u)" = 0 ] && root=(--allow-run-as-root)
export OMP_NUM_THREADS=1
one=$("$hernav" -q bench drqn "$config" --set threads=1 --json "$@")
two=$(mpirun -np 2 --oversubscribe "${root[@]}" -x OMP_NUM_THREADS "$hernav" -q bench drqn "$config" --set threads=1 --json "$@")
echo "1 rank:  $one"
echo "2 ranks: $two"
python3 - "$one" "$two" <<'PY'
import json, sys
one, two = (json.loads(s) for s in sys.argv[1:3])
print(f"episodes/s: 1 rank {one['episodes_per_s']:.3f}, 2 ranks {two['episodes_per_s']:.3f}, "
      f"ratio {two['episodes_per_s'] / one['episodes_per_s']:.2f}")
PY
