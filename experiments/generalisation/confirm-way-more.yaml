# Seeds 4 and 5 of the third final agent (issue: generalisation: confirm with 5 seeds), after
# confirm-way.yaml's seeds 2 and 3: the same configuration in a file of its own (seeds: 5), so that
# confirm-way.yaml keeps its digest. Seeds 1-3 were copied into the run folder from map-way.yaml's
# and confirm-way.yaml's, not trained again, and moved out before the report; tables.py pools all
# five. From the repository root:
#   hernav experiment experiments/generalisation/confirm-way-more.yaml --shard 1/2 &   (and 2/2 beside it)
base: ../../configs/default.yaml
notes: >-
  The third final agent (the second final agent's inputs and the map's way; 300 training rooms,
  12,000 episodes) over seeds, on the validation and development rooms only. Intervals: two-level
  bootstrap over rooms and seeds.
run_dir: runs/generalisation-confirm-way-more
seeds: 5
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
  - name: final-way
    group: generalisation
    description: "the second final agent with the map's way; 300 rooms, 12,000 episodes"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 300
    evaluate: [validation-rooms, development-rooms]
    set: [rl.train.episodes=12000, rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4,
          sim.camera.pitch_deg=-45, rl.map_way=true]
