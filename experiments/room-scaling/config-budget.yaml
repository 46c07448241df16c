# The generalisation curve's prediction tested (issue 16): config.yaml beside this file found that
# with 300 or more rooms its agents no longer overfit but underfit their 6,000 episodes. Here the
# same 300 rooms get 4x the episodes. If the budget is the limit, test-room success rises.
# Everything else is config.yaml's: the shared keys, the rooms, the evaluation.
# budget/ beside this file holds the report of a real run; README.md puts it beside the curve's.
# Paths in this file are relative to this file's folder; run_dir is relative to the current folder.
base: ../../configs/default.yaml
notes: >-
  The scaling study's rooms-300 agents (hernav's default preset, 300 generated rooms of
  seed 2, one frozen autoencoder trained on 80 other rooms, 500 greedy episodes on 100 unseen test
  rooms and on the four hand-made rooms) with 24,000 episodes x 20 updates instead of 6,000.
run_dir: runs/generalisation-budget
seeds: 2
shared:
  # The autoencoder of the default preset when these results were made (before ae.model.linear_path).
  - ae.model.latent=128
  - ae.model.linear_path=false
  - ae.train.iterations=6000
  # The same shared stage as config.yaml, so the same autoencoder (bit for bit on one revision,
  # precision and thread count).
  - dataset.generated.train_per_category=20
  - dataset.generated.test_per_category=25
  - dataset.include_sim_scenes=false
  - ae.train.augment.flip=false
  - ae.train.augment.brightness=0
  - ae.train.augment.contrast=0
  - sim.pose_cache=false
  - threads=1
  - rl.train.eval_every=1000
  - rl.eval.episodes=500
rules:
  hernav: [task.collision_ends_episode=false, rl.her.strategy=future]
generated_rooms: {seed: 2}
configs:
  - name: rooms-300-long
    group: generalisation
    description: 300 generated training rooms, 24,000 episodes (4x the curve's)
    rules: [hernav]
    train_scenes: generated
    train_rooms: 300
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=24000]
