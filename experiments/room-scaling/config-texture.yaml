# What texture randomisation buys (issue 16), added after config.yaml beside this file had run:
# its rooms-100 agents with sim.randomize.texture=0.3, against that file's plain rooms-100 and
# rooms-100-colour. Everything else is config.yaml's: the shared keys, the rooms, the evaluation.
# texture/ beside this file holds the report of a real run; README.md puts it beside the curve's.
# Paths in this file are relative to this file's folder; run_dir is relative to the current folder.
base: ../../configs/default.yaml
notes: >-
  The scaling study's rooms-100 agents (hernav's default preset, 100 generated rooms of
  seed 2, one frozen autoencoder trained on 80 other rooms, 500 greedy episodes on 100 unseen test
  rooms and on the four hand-made rooms, 6,000 episodes x 20 updates) with each room's textures
  mirrored at random, their hue turned by up to 54 degrees and their saturation x (1 +- 0.3).
  Every evaluation shows the rooms as they are.
run_dir: runs/generalisation-texture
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
  - name: rooms-100-texture
    group: generalisation
    description: 100 rooms, each texture mirrored, hue turned up to 54 degrees, saturation x (1 +- 0.3) per room
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000, sim.randomize.texture=0.3]
