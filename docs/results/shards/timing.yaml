# The shard timing of docs/experiments.md: four short runs of the default preset, one thread each,
# run by one call and by two shards side by side on the 2-core machine (docs/results/shards/README.md).
base: ../../../configs/default.yaml
notes: Shard timing, four runs of 400 episodes on one thread each.
run_dir: runs/shard-timing
seeds: 4
shared:
  - ae.train.iterations=1000
  - threads=1
  - rl.train.episodes=400
  - rl.eval.episodes=100
rules:
  thesis: [sim.collision_ends_episode=true, rl.her.strategy=thesis]
  hernav: [sim.collision_ends_episode=false, rl.her.strategy=future]
configs:
  - {name: default, rules: [hernav], evaluate: [validation]}
