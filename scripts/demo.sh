#!/usr/bin/env bash
# The default pipeline on the bundled default scene, with what hernav can do so far:
# the top-down map, camera views at the start in all four headings, and the simulator benchmark.
set -euo pipefail
hernav=${1:-build/bin/hernav}
run=${2:-runs/demo}
mkdir -p "$run"
scene=scenes/living_room/scene.yaml
"$hernav" config show configs/default.yaml --run-dir "$run" > "$run/config.resolved.yaml"
"$hernav" map "$scene" -o "$run/map.png"
for heading in 0 1 2 3; do
  "$hernav" render "$scene" --config configs/default.yaml --pose "$(python3 - "$scene" "$heading" <<'PY' 2>/dev/null || echo "0,0,$heading"
import sys, re
text = open(sys.argv[1]).read()
m = re.search(r"start:\s*\[([^\]]+)\]", text)
x, z = [float(v) for v in m.group(1).split(",")]
print(f"{x},{z},{sys.argv[2]}")
PY
)" -o "$run/view_$heading.png"
done
"$hernav" bench sim --json > "$run/bench_sim.json"
echo
echo "demo: outputs are in $run/ (map.png, view_0..3.png, bench_sim.json):"
cat "$run/bench_sim.json"
