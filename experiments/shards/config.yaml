# The shard timing: four short runs of the default preset, one thread each, run by one call and by
# two shards side by side on the 2-core machine (README.md beside this file).
# Paths in this file are relative to this file's folder; run_dir is relative to the current folder.
base: ../../configs/default.yaml
notes: Shard timing, four runs of 400 episodes on one thread each.
run_dir: runs/shard-timing
seeds: 4
shared:
  - ae.train.iterations=1000
  - threads=1
  - rl.train.episodes=400
  - rl.eval.episodes=100
rules:
  thesis: [task.collision_ends_episode=true, rl.her.strategy=thesis]
  hernav: [task.collision_ends_episode=false, rl.her.strategy=future]
configs:
  - {name: default, rules: [hernav], evaluate: [validation]}
