# The final agent confirmed with more seeds (issue: generalisation): final.yaml's "final"
# configuration, the same rooms, autoencoder and validation episodes, evaluated on the validation
# and bundled development rooms only; the sealed test sets were opened once, by final.yaml, with
# seed 1, and stay closed. From the repository root:
#   hernav experiment experiments/generalisation/confirm.yaml --shard 1/2 &   (and 2/2 beside it)
# For the study, seed 1 was final.yaml's own run, not trained again (the screen showed retrained
# runs give the same episodes); the report refuses a run folder made from another experiment
# file, so confirm/report.md covers seeds 2 and 3, and tables.py pools all three from their
# episodes files. The run folder's shared/ linked runs/generalisation-final/shared.
base: ../../configs/default.yaml
notes: >-
  The final agent (the goal in its own frame and an 8 x 4 depth strip, 300 training rooms, 12,000
  episodes) over seeds, on the validation rooms only. Intervals: two-level bootstrap over rooms and
  seeds.
run_dir: runs/generalisation-confirm
seeds: 3
shared:
  - dataset.generated.seed=1
  - dataset.generated.train_per_category=20
  - dataset.generated.test_per_category=2
  - dataset.include_sim_scenes=false
  - sim.pose_cache=false
  - threads=1
  - rl.train.eval_every=2000
  - rl.train.checkpoint_every=500
rules:
  hernav: [task.collision_ends_episode=false, rl.her.strategy=future]
generated_rooms: {seed: 2}
room_sets:
  validation: {seed: 3, rooms: 100}
  episodes: {per_room: 5, bin_edges_m: [1.0, 2.0, 3.0], seed: 1}
configs:
  - name: final
    group: generalisation
    description: "the final agent: the goal in its frame and the depth strip, 300 rooms, 12,000 episodes"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 300
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.train.episodes=12000, rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4]
