#!/usr/bin/env bash
# The default pipeline on the bundled default scene: collect -> train-ae -> train -> eval,
# all in one run folder, then where to look. First it says how long each stage took on this
# CPU's class (scripts/demo_plan.py, from experiments/default-preset/).
set -euo pipefail
hernav=${1:-build/bin/hernav}
run=${2:-runs/demo}
config=configs/default.yaml
started=$(date +%s)
if command -v python3 > /dev/null; then python3 "$(dirname "$0")/demo_plan.py" || true; fi
step() { echo; echo "== hernav $* (run folder $run)"; }

step map; "$hernav" map scenes/living_room/scene.yaml -o "$run.map.png" >/dev/null 2>&1 || true
mkdir -p "$run"
mv -f "$run.map.png" "$run/map.png" 2>/dev/null || true
step collect;  "$hernav" collect  "$config" --run-dir "$run" --force
step train-ae; "$hernav" train-ae "$config" --run-dir "$run"
step train;    "$hernav" train    "$config" --run-dir "$run"
step eval;     "$hernav" eval     "$config" --run-dir "$run" | tee "$run/eval.txt"

echo
echo "demo: done in $(( $(date +%s) - started )) s. The report is in $run/:"
echo "  eval/eval.json, eval/learning_curves.png, eval/trajectories.png, eval/steps.png, eval/actions.png"
echo "  ae_loss.png, recon_train.png, recon_validation.png, recon_test.png, train.csv, eval.csv, config.resolved.yaml"
