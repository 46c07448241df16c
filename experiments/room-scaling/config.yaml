# How success on unseen rooms scales with the number of training rooms (issue 16; ProcTHOR's
# question on our generator), and what each domain-randomisation option buys.
# From the repository root, `hernav experiment experiments/room-scaling/config.yaml` runs it all
# (resumable; shards: docs/experiments.md) and writes runs/generalisation/report/ with the scaling
# plot. README.md beside this file holds the report of a real run.
# Paths in this file are relative to this file's folder; run_dir is relative to the current folder.
base: ../../configs/default.yaml
notes: >-
  Agents on hernav's default preset (64x64 frames, latent 128, LSTM 128, dense 256; shaped reward,
  HER future, images and positions, hernav's collision rule), 6,000 episodes x 20 updates each,
  trained on the first 10, 30, 100, 300 or 1,000 rooms of one generated sequence (seed 2, the four
  categories in turn). One frozen autoencoder for all, trained on 80 other generated rooms (seed 1,
  20 per category). Every agent is evaluated, 500 greedy episodes per set, on the same 100 test
  rooms (seed 1, after the autoencoder's; never seen by any agent or the autoencoder) and on the
  four hand-made rooms of scenes/, which the generator never made. The randomised agents train on
  100 rooms with one sim.randomize option each; every evaluation shows the rooms as they are.
run_dir: runs/generalisation
seeds: 2
shared:
  # The autoencoder of the default preset when these results were made (before ae.model.linear_path).
  - ae.model.latent=128
  - ae.model.linear_path=false
  - ae.train.iterations=6000
  # The autoencoder's rooms and the test rooms, both from the dataset's generator (seed 1).
  - dataset.generated.train_per_category=20
  - dataset.generated.test_per_category=25
  # The bundled living room is an evaluation room here, so the autoencoder does not see it.
  - dataset.include_sim_scenes=false
  - ae.train.augment.flip=false
  - ae.train.augment.brightness=0
  - ae.train.augment.contrast=0
  # Training rooms are encoded pose by pose (every reachable pose, once); their frames are not kept.
  - sim.pose_cache=false
  - threads=1
  # The periodic evaluation (eval.csv, on the training rooms) only every 1,000 episodes: the
  # numbers that count are the final ones on unseen rooms.
  - rl.train.eval_every=1000
  - rl.eval.episodes=500
rules:
  thesis: [task.collision_ends_episode=true, rl.her.strategy=thesis]
  hernav: [task.collision_ends_episode=false, rl.her.strategy=future]
# The agents' rooms: not the dataset's seed, so neither the autoencoder's nor the test rooms.
generated_rooms: {seed: 2}
configs:
  - name: rooms-10
    group: generalisation
    description: 10 generated training rooms
    rules: [hernav]
    train_scenes: generated
    train_rooms: 10
    curve: rooms
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000]
  - name: rooms-30
    group: generalisation
    description: 30 generated training rooms
    rules: [hernav]
    train_scenes: generated
    train_rooms: 30
    curve: rooms
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000]
  - name: rooms-100
    group: generalisation
    description: 100 generated training rooms
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    curve: rooms
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000]
  - name: rooms-300
    group: generalisation
    description: 300 generated training rooms
    rules: [hernav]
    train_scenes: generated
    train_rooms: 300
    curve: rooms
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000]
  - name: rooms-1000
    group: generalisation
    description: 1,000 generated training rooms
    rules: [hernav]
    train_scenes: generated
    train_rooms: 1000
    curve: rooms
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000]
    target: 0.85

  # Domain randomisation on 100 rooms, one option at a time and all together (against rooms-100).
  - name: rooms-100-colour
    group: generalisation
    description: 100 rooms, each material's colour x (1 + U(-0.3, 0.3)) per room
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000, sim.randomize.colour=0.3]
  - name: rooms-100-light
    group: generalisation
    description: 100 rooms, light turned up to 30 degrees and x U(0.7, 1.3) per room
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000, sim.randomize.light_deg=30,
          sim.randomize.light_intensity=0.3]
  - name: rooms-100-camera
    group: generalisation
    description: 100 rooms, camera height +- 0.1 m and pitch +- 5 degrees per room
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000,
          sim.randomize.camera_height_m=0.1, sim.randomize.camera_pitch_deg=5]
  - name: rooms-100-all
    group: generalisation
    description: 100 rooms, all of the above
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [test, bundled]
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.train.episodes=6000, sim.randomize.colour=0.3,
          sim.randomize.light_deg=30, sim.randomize.light_intensity=0.3, sim.randomize.camera_height_m=0.1,
          sim.randomize.camera_pitch_deg=5]
