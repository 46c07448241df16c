# The thesis's own sizes (tables A.1-A.3, §4.2-4.3): 256x256 frames, the table-A.3 autoencoder
# trained for 40,000 iterations, LSTM 256 / FC 512, 15,000 episodes of 40 updates, evaluation of
# 100 episodes every 4,000, under the thesis's rules (a collision ends the episode at -1, the
# thesis's HER). On 2 CPU cores this takes many hours; configs/default.yaml is the fast preset.
# Values the thesis leaves open are fixed here and explained in docs/agent.md.
run_dir: runs/thesis
seed: 1
threads: 2
adapt_threads: true  # drop to one thread while that is faster (a busy machine); results are the same
sim:
  scenes: [../scenes/living_room/scene.yaml]
  grid_size: 0.18
  actions: core
  camera: {width: 256, height: 256, fov_deg: 90}
task:
  success_distance: 0.36
  max_steps: 200
  collision_ends_episode: true
  reward: {kind: shaped, collision: -1.0}
dataset:
  frames_per_scene: 160
  include_sim_scenes: true
  generated: {train_per_category: 20, test_per_category: 10, seed: 1}
ae:
  model:
    resolution: 256
    latent: 512
    bottleneck_channels: 16
    encoder_widths: [4, 8, 16, 32, 64, 128]
    encoder_strides: [2, 2, 2, 2, 2, 1]
    decoder_widths: [256, 128, 64, 32, 16, 3]
    decoder_strides: [2, 2, 2, 2, 2, 1]
  train:
    iterations: 40000
    batch_size: 32
    eval_batch_size: 16
    eval_every: 500
    checkpoint_every: 500
    learning_rate: 0.001
    clip_value: 1.0
rl:
  inputs: images_and_positions
  network: {lstm_units: 256, fc_units: 512}
  update: {gamma: 0.98, learning_rate: 0.001, target: target_max, target_update: copy, copy_every: 1000}
  her: {enabled: true, strategy: thesis, k: 4}
  epsilon: {start: 1.0, floor: 0.01, n: 1000, decay_per: episode}
  replay: {capacity: 200000, sequence_length: 8, batch_size: 32}
  train:
    episodes: 15000
    updates_per_episode: 40
    warmup_transitions: 1000
    eval_every: 4000
    eval_episodes: 100
    checkpoint_every: 100
  eval: {episodes: 100}
