# hernav's default preset: small and fast, for a laptop's CPU. The whole pipeline
# (collect -> train-ae -> train -> eval) takes about 6 minutes on 2 cores with AMX, where
# `precision: auto` runs the networks in bf16; elsewhere auto means fp32 and the autoencoder's
# steps take about 3x as long (experiments/bf16/).
# Paths are relative to this file; run_dir is relative to the folder you run hernav from.
# `hernav config show` lists every key with its default and meaning.
run_dir: runs/default
seed: 1
threads: 2
adapt_threads: true  # drop to one thread while that is faster (a busy machine); results are the same
precision: auto  # bf16 where the CPU has AMX, else fp32
sim:
  scenes: [../scenes/living_room/scene.yaml]  # thesis scale: about 781 reachable cells
  grid_size: 0.18
  actions: core
  camera: {width: 64, height: 64}
task:
  success_distance: 0.36
  max_steps: 200
  collision_ends_episode: false   # hernav variant: a blocked move fails and costs (task.reward.collision)
  reward: {kind: shaped, collision: -1.0}
dataset:
  frames_per_scene: 160
  include_sim_scenes: true
  generated: {train_per_category: 20, test_per_category: 2, seed: 7}
ae:
  model:
    resolution: 64
    # 512 numbers and a linear autoencoder beside the convolutions: 26-27 dB PSNR instead of about
    # 22 (table A.3's convolutions alone code these frames worse than PCA;
    # experiments/autoencoder-probes/).
    latent: 512
    linear_path: true
    bottleneck_channels: 16
    encoder_widths: [8, 16, 32, 64, 64, 64]
    encoder_strides: [2, 2, 2, 2, 1, 1]
    decoder_widths: [64, 64, 32, 16, 8, 3]
    decoder_strides: [2, 2, 2, 2, 1, 1]
  train:
    iterations: 3000
    lr_schedule: cosine
    eval_every: 500
    checkpoint_every: 500
    # Mirrored and colour-jittered training images: validation/training loss 1.13 instead of ~1.3.
    augment: {flip: true, brightness: 0.2, contrast: 0.2}
rl:
  inputs: images_and_positions
  network: {lstm_units: 128, fc_units: 256}
  her: {enabled: true, strategy: future, k: 4}
  epsilon: {n: 150, decay_per: episode}
  replay: {capacity: 200000, sequence_length: 8, batch_size: 32}
  train:
    episodes: 1500
    updates_per_episode: 20
    warmup_transitions: 2000
    eval_every: 250
    eval_episodes: 100
    checkpoint_every: 50
  eval: {episodes: 100}
