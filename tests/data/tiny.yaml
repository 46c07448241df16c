# The smallest pipeline that runs every stage: the 2.4 m test room at 32x32, a small
# autoencoder, a few short episodes (tests of the command line; paths are relative to this file).
threads: 1
sim:
  scenes: [small_room/scene.yaml]
  camera: {width: 32, height: 32}
task:
  max_steps: 30
dataset:
  frames_per_scene: 24
  generated: {train_per_category: 0, test_per_category: 1, categories: [bathroom], seed: 3}
ae:
  model: {resolution: 32, latent: 16, bottleneck_channels: 4,
          encoder_widths: [4, 8, 8, 8, 8, 8], encoder_strides: [2, 2, 2, 2, 1, 1],
          decoder_widths: [8, 8, 8, 8, 4, 3], decoder_strides: [2, 2, 2, 2, 1, 1]}
  train: {iterations: 20, eval_every: 10, checkpoint_every: 10, batch_size: 8, eval_batch_size: 8}
rl:
  network: {lstm_units: 16, fc_units: 16}
  replay: {batch_size: 4}
  train: {episodes: 12, updates_per_episode: 2, warmup_transitions: 20, eval_every: 6,
          eval_episodes: 4, checkpoint_every: 6}
  eval: {episodes: 5}
