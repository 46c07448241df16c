# The thesis's table A.4 (and §4.5.1's HER-off agent), a HER ablation and generalisation to unseen
# scenes, on hernav's fast default preset. From the repository root,
# `hernav experiment experiments/table-a4/config.yaml` runs it all (resumable: run it again after
# an interruption), then writes runs/table-a4/report/. docs/experiments.md explains every key;
# README.md beside this file holds the report of a real run.
# Paths in this file are relative to this file's folder; run_dir is relative to the current folder.
base: ../../configs/default.yaml
notes: >-
  The thesis's sizes (256x256 frames, table A.3, 15,000 episodes x 40 updates) cost about 30 hours
  per configuration on a 2-core CPU, so this run uses hernav's default preset: 64x64 frames, a
  128-d latent, LSTM 128 and dense 256, 1,500 episodes x 20 updates (3,000 for the multi-scene
  agent), epsilon decaying per episode with n = 150. Every run is evaluated on 500 greedy episodes
  of the thesis's protocol (a collision fails the episode) per evaluation set: validation (goals in
  held-out blocks of the training room), train (its training goals), test (rooms never seen). For
  the thesis's sizes, set
  `base: ../../configs/thesis.yaml`.
run_dir: runs/table-a4
seeds: 3
# One dataset and one autoencoder for every run: 20 generated training rooms and 10 held-out rooms
# per category (thesis §4.1), plus the default living room the table's agents train in.
# With 81 training rooms the autoencoder needs no augmentation (the default preset's 21 do).
shared:
  # The autoencoder of the default preset when these results were made (before ae.model.linear_path).
  - ae.model.latent=128
  - ae.model.linear_path=false
  - ae.train.iterations=6000
  - dataset.generated.train_per_category=20
  - dataset.generated.test_per_category=10
  - ae.train.augment.flip=false
  - ae.train.augment.brightness=0
  - ae.train.augment.contrast=0
  # One thread per run: on a shared or small machine two shards side by side (`--shard 1/2` and
  # `--shard 2/2`, docs/experiments.md) use the cores better than two OpenMP threads in one run.
  - threads=1
  # 500 episodes per evaluation set: a 95 % rate is then known to about ±2 points (docs/experiments.md).
  - rl.eval.episodes=500
rules:
  # The thesis's rules: a collision ends the episode at -1; HER copies whole episodes (algorithm 6).
  thesis: [task.collision_ends_episode=true, rl.her.strategy=thesis]
  # hernav's variant: a blocked move fails and costs -1 but the episode goes on (AI2-THOR's rule),
  # so a collision no longer pays better than walking; HER relabels each sampled sequence (future).
  hernav: [task.collision_ends_episode=false, rl.her.strategy=future]
configs:
  - name: shaped-images
    row: "1"
    description: shaped reward, HER, images only
    set: [task.reward.kind=shaped, rl.inputs=images_only]
    thesis_success: 0.50
    target: 0.90
  - name: shaped-positions
    row: "2"
    description: shaped reward, HER, images and positions
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions]
    evaluate: [validation, train, test]   # test: also the single-scene baseline of the generalisation section
    thesis_success: 0.72
    target: 0.95
  - name: sparse-images
    row: "3"
    description: sparse reward, HER, images only
    set: [task.reward.kind=sparse, rl.inputs=images_only]
    thesis_success: 0.06
    target: 0.70
  - name: sparse-positions
    row: "4"
    description: sparse reward, HER, images and positions
    set: [task.reward.kind=sparse, rl.inputs=images_and_positions]
    thesis_success: 0.08
    target: 0.80
  - name: shaped-extended
    row: "5"
    description: shaped reward, HER, images and positions, extended actions (6)
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, sim.actions=extended]
    thesis_success: 0.63
    target: 0.95
  - name: shaped-no-her
    row: "6"
    description: shaped reward, no HER, images and positions
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, rl.her.enabled=false]
    thesis_success: 0.85

  # HER ablation: sparse reward, images and positions, hernav's collision rule; the `set` keys come
  # after the rules' keys, so each strategy below replaces the rules' one.
  - name: her-off
    group: her-ablation
    description: sparse reward without HER
    rules: [hernav]
    seeds: 1
    set: [task.reward.kind=sparse, rl.her.enabled=false, rl.train.eval_every=100, rl.train.eval_episodes=50]
  - name: her-thesis
    group: her-ablation
    description: the thesis's episode copies (algorithm 6)
    rules: [hernav]
    seeds: 1
    set: [task.reward.kind=sparse, rl.her.strategy=thesis, rl.train.eval_every=100, rl.train.eval_episodes=50]
  - name: her-final
    group: her-ablation
    description: final, one goal per sequence
    rules: [hernav]
    seeds: 1
    set: [task.reward.kind=sparse, rl.her.strategy=final, rl.train.eval_every=100, rl.train.eval_episodes=50]
  - name: her-episode
    group: her-ablation
    description: episode, one goal per sequence
    rules: [hernav]
    seeds: 1
    set: [task.reward.kind=sparse, rl.her.strategy=episode, rl.train.eval_every=100, rl.train.eval_episodes=50]
  - name: her-future
    group: her-ablation
    description: future (k = 4), one goal per sequence
    rules: [hernav]
    seeds: 1
    set: [task.reward.kind=sparse, rl.her.strategy=future, rl.train.eval_every=100, rl.train.eval_episodes=50]

  # Generalisation (the thesis's future work): train on the 81 training rooms, evaluate on the 40
  # held-out ones, against the single-scene agent of row 2 evaluated on the same rooms.
  - name: multi-scene
    group: generalisation
    description: shaped reward, HER, images and positions, trained on every training room
    rules: [hernav]
    train_scenes: dataset
    set: [task.reward.kind=shaped, rl.inputs=images_and_positions, sim.pose_cache=false, rl.train.episodes=3000]
    evaluate: [test]
    target: 0.50
