# hernav's default preset: small and fast, for a laptop's CPU.
# Paths are relative to this file; run_dir is relative to the folder you run hernav from.
run_dir: runs/default
seed: 1
threads: 2
sim:
  scenes: [../scenes/living_room/scene.yaml]
  grid_size: 0.18
  agent_radius: 0.15
  success_distance: 0.36
  max_steps: 200
  collision_ends_episode: true
  actions: core
  pose_cache: true
  camera:
    width: 256
    height: 256
    fov_deg: 90
