# hernav's default preset: small and fast, for a laptop's CPU. The whole pipeline
# (collect -> train-ae -> train -> eval) takes a few minutes on 2 cores; the same model and
# iteration counts on every CPU, where `precision: auto` picks the arithmetic and
# `conv_library: auto` the library of the fp32 convolutions (experiments/default-preset/ has the
# times per CPU class).
# Paths are relative to this file; run_dir is relative to the folder you run hernav from.
# `hernav config show` lists every key with its default and meaning.
run_dir: runs/default
seed: 1
threads: 2
adapt_threads: true  # drop to one thread while that is faster (a busy machine); results are the same
precision: auto  # bf16 where the CPU has bf16 products (AMX, AVX512-BF16), else fp32
conv_library: auto  # fp32 convolutions on oneDNN where measured faster (AVX2), else on Eigen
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
    # The linear path starts at the training frames' 512 principal components (a randomised SVD,
    # seconds) and the convolutions learn what PCA misses: 400 iterations reach the PSNR that 3,000
    # from a zero start did (experiments/default-preset/).
    linear_start: pca
    iterations: 400
    lr_schedule: cosine
    eval_every: 100
    checkpoint_every: 100
    # Mirrored and colour-jittered training images: validation/training loss 1.13 instead of ~1.3.
    augment: {flip: true, brightness: 0.2, contrast: 0.2}
rl:
  inputs: images_and_positions
  # The code's 64 leading principal components into an LSTM of 64: the same success as the whole
  # code into 128, in a fifth of the time per episode (experiments/default-preset/).
  network: {lstm_units: 64, fc_units: 128}
  her: {enabled: true, strategy: future, k: 4}
  epsilon: {n: 150, decay_per: episode}
  replay: {capacity: 200000, sequence_length: 8, batch_size: 32}
  train:
    latent_components: 64
    episodes: 1500
    updates_per_episode: 20
    warmup_transitions: 2000
    eval_every: 250
    eval_episodes: 100
    checkpoint_every: 50
  eval: {episodes: 100}
