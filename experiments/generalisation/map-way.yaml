# The map's way as the learned agent's input (issue: generalisation), after the visit memory. The
# masked evaluations and the oracle-trained agents showed that the learned agents do not find the
# way round in the hand-made rooms even when they cannot collide; map_planner.py, without learning,
# found it from the same depth images (rooms-second/ 92.0 % against 58.0 %). rl.map_way
# (docs/agent.md) gives the agent that planner's next move: a map of the moves its episode's depth
# images showed blocked or that collided, and a breadth-first search from the goal over it. Choices
# are made on the validation rooms, the nine development rooms of rooms/ and rooms-second/ (opened
# by the second test, played with `hernav eval --episodes-file`, README "Reproduce"). From the
# repository root:
#   hernav experiment experiments/generalisation/map-way.yaml --shard 1/2 &   (and 2/2 beside it)
base: ../../configs/default.yaml
notes: >-
  The map's way added to near-field's down-45 row (the goal in its frame, an 8 x 4 depth strip, the
  camera pitched 45 degrees down; 100 generated training rooms, 6,000 episodes) and to the second
  final agent (the same inputs; 300 rooms, 12,000 episodes). The same frozen autoencoder, rooms and
  episodes files as near-field.yaml and final-second.yaml, so every row pairs with its row there.
  Intervals: two-level bootstrap over rooms and seeds.
run_dir: runs/generalisation-map-way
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
  - name: down-45-way
    group: generalisation
    description: "near-field's down-45 with the map's way; 100 rooms, 6,000 episodes"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, development-rooms]
    set: [rl.train.episodes=6000, rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4,
          sim.camera.pitch_deg=-45, rl.map_way=true]
