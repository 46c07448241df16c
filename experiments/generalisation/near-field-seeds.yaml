# Seeds 2 and 3 of near-field.yaml's down-45 (the camera pitched 45 degrees down), to pair seed by
# seed with the first screen's compass-depth seeds 2 and 3 (config.yaml; played on the development
# rooms by hernav eval, README "Reproduce"). Seed 1 is near-field.yaml's own run, copied into the
# run folder, not trained again, and moved out before the report. The rest as near-field.yaml:
#
# Obstacles close to the agent (issue: generalisation), after the sealed test was opened. The final
# agent missed the hand-made target, most failures being collisions with what its level camera
# (0.9 m high, 90° field) cannot see: low furniture closer than about 0.9 m and the floor beside
# its body. This screen points the camera down, so that the depth strip covers the floor next to
# the agent, on the screen's 100 training rooms. Choices are made on the validation rooms and on
# the nine hand-made rooms of rooms/, which the opened test made development rooms; a new sealed
# set (rooms-second/, final-second.yaml) judges the result. From the repository root:
#   hernav experiment experiments/generalisation/near-field-seeds.yaml --shard 1/2 &   (and 2/2 beside it)
base: ../../configs/default.yaml
notes: >-
  near-field.yaml's down-45 (the goal in its frame, an 8 x 4 depth strip, the camera pitched 45
  degrees down; 100 generated training rooms, 6,000 episodes) over seeds, on the validation and
  development rooms. Intervals: two-level bootstrap over rooms and seeds.
run_dir: runs/generalisation-nearfield-seeds
seeds: 3
shared:
  - dataset.generated.seed=1
  - dataset.generated.train_per_category=20
  - dataset.generated.test_per_category=2
  - dataset.include_sim_scenes=false
  - sim.pose_cache=false
  - threads=1
  - rl.train.episodes=6000
  - rl.train.eval_every=2000
  - rl.train.checkpoint_every=500
rules:
  hernav: [task.collision_ends_episode=false, rl.her.strategy=future]
generated_rooms: {seed: 2}
room_sets:
  validation: {seed: 3, rooms: 100}
  development:
    - rooms/bathroom_family/scene.yaml
    - rooms/bedroom_master/scene.yaml
    - rooms/bedroom_small/scene.yaml
    - rooms/kitchen_galley/scene.yaml
    - rooms/kitchen_island/scene.yaml
    - rooms/living_divided/scene.yaml
    - rooms/living_lshape/scene.yaml
    - rooms/office_miniworld/scene.yaml
    - rooms/washroom_miniworld/scene.yaml
  episodes: {per_room: 5, bin_edges_m: [1.0, 2.0, 3.0], seed: 1}
configs:
  - name: down-45
    group: generalisation
    description: the camera pitched 45 degrees down (it sees the floor at its feet, up to the horizon)
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, development-rooms]
    set: [rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4, sim.camera.pitch_deg=-45]
