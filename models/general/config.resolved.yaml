run_dir: models/general  # folder shared by all stages of one pipeline (relative to the current folder)
seed: 1  # seed of every random stream of the run
threads: 1  # worker threads (OpenMP); 0 = OMP_NUM_THREADS or all cores
adapt_threads: true  # train and train-ae run their repeated work (updates, episodes, autoencoder steps) on `threads` or on one thread, whichever is timed faster now (one is, several times, while other processes keep a core busy); no result depends on the thread count (docs/scaling.md)
precision: fp32  # arithmetic of the networks' products (the autoencoder's convolutions and dense layers in train-ae, the Q-network's LSTM and dense layers in train and eval): fp32 (Eigen, portable), bf16 (operands and activations in bfloat16 through oneDNN; fp32 accumulation, weights, Adam and loss), or auto (bf16 where the CPU has AMX, else fp32); docs/nn.md
sim:
  scenes: [../../scenes/living_room/scene.yaml]  # scene.yaml files; each episode draws one
  grid_size: 0.18  # grid cell size in metres
  agent_radius: 0.15  # agent cylinder radius in metres
  agent_height: 1.0  # agent cylinder height in metres
  actions: core  # core (ahead, turn left/right) or extended (+ back, left, right)
  pose_cache: false  # render each (cell, heading) once and reuse the frame
  renderer: auto  # EGL platform: auto (GPU device, else Mesa surfaceless), device, surfaceless
  render_threads: 2  # threads drawing frames asked for together: 2 adds a second llvmpipe display (the same pixels, more frames per second on a CPU; a GPU draws with 1)
  camera:
    width: 64  # image width in pixels
    height: 64  # image height in pixels
    fov_deg: 90.0  # vertical field of view in degrees
    height_m: 0.9  # camera height above the floor in metres
    pitch_deg: -45.0  # camera pitch in degrees (positive looks up)
    depth: true  # also render a depth image
  randomize:
    colour: 0.0  # per-room tint of every material: colour x (1 + U(-c, c)) per channel
    light_deg: 0.0  # per-room turn of the light direction, up to this many degrees
    light_intensity: 0.0  # per-room light strength x U(1 - a, 1 + a)
    camera_height_m: 0.0  # per-room camera height jitter, +- metres
    camera_pitch_deg: 0.0  # per-room camera pitch jitter, +- degrees
    texture: 0.0  # per-room change of every texture: mirrored at random, hue turned by up to t x 180 degrees, saturation x (1 +- t)
    seed: 1  # seed of the looks (with each room's name)
task:
  success_distance: 0.36  # success within this distance of the goal (m)
  max_steps: 200  # steps before a time-out
  collision_ends_episode: false  # true: a collision fails the episode (thesis); false: the move fails and the episode goes on
  stop_action: false  # false: an episode succeeds on entering the success distance (the thesis's "oracle stop"); true: the agent has one more action, STOP, and succeeds only by stopping within it (Habitat's PointNav rule)
  goal_split:
    validation: 0.2  # share of each room's goal blocks held out as validation goals (0: none)
    block_m: 0.72  # side of the square blocks the goals are split by, in metres
    seed: 1  # seed of the split (fixed across runs, so every run holds out the same goals)
    guard_m: 0.0  # drop training goals within this distance of a held-out goal (0: none; success_distance + a cell: no held-out goal is reached by going to a training goal)
  reward:
    kind: shaped  # shaped (thesis eq. 3.2) or sparse (eq. 3.3)
    distance: euclidean  # what the shaped reward's closer/farther measures: euclidean (thesis) or geodesic (the grid's shortest way, so a detour round furniture is not punished); success is judged on the straight line either way
    collision: -1.0  # reward of a collision: -1 in the thesis; -1/(1-gamma) (e.g. -50) removes the incentive to crash
    wrong_stop: -5.0  # with task.stop_action, the reward of STOP away from the goal; -5 is the return of a step closer (-0.1) forever at gamma 0.98, so that giving up is never cheaper than walking on
dataset:
  path: ""  # dataset folder; empty: <run_dir>/dataset (several runs may share one)
  frames_per_scene: 160  # frames from random-policy rollouts per scene (thesis: 160)
  train_scenes: []  # scene.yaml files of the training split
  test_scenes: []  # scene.yaml files of the test split (rooms never trained on)
  include_sim_scenes: false  # add sim.scenes to the training split
  overwrite: false  # replace an existing dataset (otherwise collect refuses)
  generated:
    train_per_category: 20  # generated training rooms per category
    test_per_category: 2  # generated test rooms per category (never trained on)
    seed: 1  # generator seed (the test rooms are the rooms after the training ones)
    categories: [kitchen, living_room, bedroom, bathroom]  # room categories to generate
ae:
  model:
    resolution: 64  # input image side in pixels
    channels: 3  # image channels
    latent: 512  # latent code size
    bottleneck_channels: 16  # channels of the decoder's first feature map
    encoder_widths: [8, 16, 32, 64, 64, 64]  # filters of each encoder residual block
    encoder_strides: [2, 2, 2, 2, 1, 1]  # stride (1 or 2) of each encoder block
    decoder_widths: [64, 64, 32, 16, 8, 3]  # filters of each decoder block; the last is `channels`
    decoder_strides: [2, 2, 2, 2, 1, 1]  # upsampling (1 or 2) of each decoder block
    linear_path: true  # add a linear autoencoder beside the convolutions (not in table A.3): code += W pixels, reconstruction += W^T code, one weight both ways as PCA's; the model then holds PCA's code as a special case (docs/autoencoder.md)
  train:
    iterations: 400  # training iterations (thesis: 40000)
    batch_size: 32  # frames per training batch (thesis: 32)
    eval_batch_size: 16  # frames per evaluation batch (thesis: 16)
    eval_every: 100  # evaluate on the validation frames and test rooms every N iterations
    eval_frames: 512  # frames per split and evaluation (a fixed subset)
    validation_frames: 0.1  # share of the training rooms' frames held out from training; ae_best.ckpt is the lowest loss on them
    checkpoint_every: 100  # write ae_latest.ckpt every N iterations
    learning_rate: 0.001  # Adam step size (thesis: 1e-3)
    lr_schedule: cosine  # step size over the run: constant (thesis), or cosine from learning_rate to 1 % of it at the last iteration
    clip_value: 1.0  # clip gradients to [-v, v] (thesis: 1; 0: off)
    resume: true  # continue from the run folder's ae_latest.ckpt when there is one
    linear_start: pca  # how the linear path (ae.model.linear_path) starts: zero, or pca (the training frames' principal components by a randomised SVD, the convolutions' part of the code and the picture at zero)
    augment:
      flip: true  # mirror half the training images left-right
      brightness: 0.2  # per-image colour offset U(-b, b) in standard deviations (0: off)
      contrast: 0.2  # per-image colour scale 1 + U(-c, c) (0: off)
rl:
  inputs: images_and_positions  # what the LSTM sees besides goal and previous action: images_and_positions, images_only or blind (the position without the image: a reference)
  oracle: false  # mask the moves that would collide, in training and evaluation (a reference: perfect obstacle perception)
  goal_frame: agent  # the goal as world (x, z) (thesis) or in the agent's frame: distance, sin/cos of its bearing and of the heading (PointNav's GPS + compass)
  depth_strip:
    columns: 8  # depth blocks across the view given to the agent, each the nearest depth it holds (0: none); turns on sim.camera.depth
    rows: 4  # depth blocks down the view
    max_m: 2.0  # depths are clipped at this many metres, then scaled to [0, 1]
  visit_memory: false  # give the agent how often this episode was in its cell before and entered each neighbouring cell (ahead, right, behind, left), each capped at 3: a memory of where it has been, to leave loops
  map_way: true  # give the agent the next move on the shortest way to the goal over a map of the moves this episode's depth images showed blocked or that collided (ahead, right, behind, left, or none known); turns on sim.camera.depth
  network:
    lstm_units: 64  # LSTM hidden size
    fc_units: 128  # hidden dense layer after the LSTM
  update:
    gamma: 0.98  # discount
    learning_rate: 0.001  # Adam step size
    target_update: polyak  # polyak (blend every update) or copy (hard copy every copy_every updates)
    polyak: 0.05  # fraction of the online network mixed into the target per update
    copy_every: 1000  # updates between hard copies of the online network into the target (the thesis's C)
    loss: mse  # TD loss
    huber_delta: 1.0  # Huber loss threshold
    target: double  # double (double DQN) or target_max (the thesis's max over the target network)
    clip_value: 0.0  # clamp each gradient to [-v, v] (0: off)
    clip_norm: 0.0  # clip the gradients' global norm (0: off)
    n_step: 1  # n-step returns: sum n rewards, then bootstrap (fewer where the sequence or the episode ends first)
  replay:
    capacity: 200000  # transitions kept (oldest episodes are dropped)
    sequence_length: 8  # tau: steps per replayed sequence
    batch_size: 32  # sequences per update
    burn_in: 0  # steps before each sequence that warm the LSTM up and carry no loss (R2D2)
    loss_steps: all  # which steps of a sequence the TD loss covers: all, or last (eq. 3.5)
    stored_state: false  # start each sequence from the LSTM state the agent had there (R2D2), not from zeros
  her:
    enabled: true  # relabel goals with positions actually reached
    strategy: future  # thesis (stored random copies), final, episode or future
    k: 4  # relabelled goals per real one: a ratio k/(k+1) (thesis: k stored copies)
  epsilon:
    start: 1.0  # initial ε
    floor: 0.01  # smallest ε
    n: 150.0  # eq. 4.1: ε is multiplied by (1 - 1/n) at each decay
    decay_per: episode  # decay after every step or every episode
    floor_at: 0.0  # reach the floor after this share of rl.train.episodes (0: use n); needs decay_per: episode
  train:
    episodes: 12000  # training episodes (thesis: 15000)
    updates_per_episode: 20  # gradient updates after each episode (thesis: 40)
    envs: 1  # environments stepped in parallel on worker threads, actions from one batched forward pass; after each round of envs episodes, updates_per_episode updates (of update_batch sequences; docs/scaling.md)
    update_batch: scaled  # sequences per update when envs > 1: scaled = envs x batch_size (each episode replays as many sequences as with one env), fixed = batch_size (OpenAI baselines' HER with parallel rollouts: each episode replays 1/envs as many and costs about 1/envs the time; docs/scaling.md)
    warmup_transitions: 2000  # transitions in the replay before updates start
    eval_every: 2000  # greedy evaluation every N episodes (thesis: 4000)
    eval_episodes: 100  # episodes per evaluation (thesis: 100)
    checkpoint_every: 500  # episodes between checkpoints
    encoder: ""  # autoencoder checkpoint (empty: <run_dir>/ae_best.ckpt); its own architecture, whatever ae.model says
    latent_cache: ""  # folder that keeps every room's pose codes per encoder, camera and room, so that runs on the same rooms encode each pose once (empty: off; experiments use shared/latent-cache)
    normalize_latents: true  # standardise latent codes per dimension (over training poses)
    latent_components: 64  # 0: the network sees the encoder's whole code; N: only its N leading principal components over the training poses, each scaled to unit variance (a smaller, faster LSTM input; docs/agent.md)
    resume: true  # continue from <run_dir>/agent_latest.ckpt when there is one
  eval:
    episodes: 100  # greedy episodes
    scenes: []  # scenes to evaluate on (empty: sim.scenes)
    goals: train  # goals of the evaluation episodes: train, validation (the held-out goal blocks, task.goal_split) or any
    seed: 12345  # seed of the evaluation episodes (the same set for every checkpoint)
