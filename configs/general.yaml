# hernav's agent for rooms it has never seen (experiments/generalisation/): an experiment file, so
# that one command makes its rooms, its autoencoder and the agent:
#   hernav experiment configs/general.yaml
# then, on a room of your own (the run's own config is used when no config is given):
#   hernav eval --run-dir runs/general/runs/general/hernav/seed-1 --scene my_room/scene.yaml
# models/general/ holds this agent, trained (hernav eval --run-dir models/general --scene ...).
# The autoencoder trains on 80 generated rooms (generator seed 1), the agent on 300 others (seed 2)
# with the goal in its own frame (distance, bearing, heading), an 8 x 4 depth strip, the camera
# pitched 45 degrees down (so that the depth sees the floor beside it) and the map's way (the next
# move on the shortest way over a map of its depth images: the study's third final agent); it is
# measured on 100 validation rooms (seed 3) it never saw. Under an hour on 2 cores.
base: default.yaml
notes: the final agent of experiments/generalisation/, as a preset
run_dir: runs/general
seeds: 1
shared:
  - dataset.generated.seed=1
  - dataset.generated.train_per_category=20
  - dataset.generated.test_per_category=2
  - dataset.include_sim_scenes=false
  - sim.pose_cache=false
  - threads=1
  - rl.train.eval_every=2000
  - rl.train.checkpoint_every=500
rules:
  hernav: [task.collision_ends_episode=false, rl.her.strategy=future]
generated_rooms: {seed: 2}
room_sets:
  validation: {seed: 3, rooms: 100}
  episodes: {per_room: 5, bin_edges_m: [1.0, 2.0, 3.0], seed: 1}
configs:
  - name: general
    group: generalisation
    description: "the goal in the agent's frame, the depth strip, the camera 45 degrees down, the map's way; 300 rooms, 12,000 episodes"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 300
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.train.episodes=12000, rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4,
          sim.camera.pitch_deg=-45, rl.map_way=true]
