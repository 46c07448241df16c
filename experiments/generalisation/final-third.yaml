# The third sealed test of the generalisation study (issue: generalisation). The second test met the
# generated-room target and missed the hand-made one by 27 points; its hand-made rooms became
# development rooms, where map-way.yaml screened the map's way (rl.map_way: the next move on the
# shortest way over a map of the agent's own depth images) on the second final agent. This file
# plays that agent (trained by map-way.yaml, its run copied into this run folder, not trained
# again) beside the second final agent and the second test's reference rows (their runs copied
# from final-second.yaml's folder, their second-test evaluations removed) on the validation and
# development rooms and, once, on two new sealed sets: 200 generated rooms of generator seed 6 and
# the hand-made rooms of rooms-third/. From the repository root:
#   hernav experiment experiments/generalisation/final-third.yaml --shared-only   (draws the episodes files)
#   hernav experiment experiments/generalisation/final-third.yaml --open-test-set
base: ../../configs/default.yaml
notes: >-
  The third final agent (the second final agent's inputs and the map's way; 300 training rooms,
  12,000 episodes) against the second final agent and the reference rows of the second test (100
  rooms, 6,000 episodes): the default preset's agent (baseline), blind and oracle. The same frozen
  autoencoder as the screen (80 rooms of seed 1). Intervals: two-level bootstrap over rooms and
  seeds; differences are paired, to the first row.
run_dir: runs/generalisation-final-third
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
  test: {seed: 6, rooms: 200}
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
  hand_made:
    - rooms-third/bathroom_rolltop/scene.yaml
    - rooms-third/bathroom_wetroom/scene.yaml
    - rooms-third/bedroom_bunk/scene.yaml
    - rooms-third/bedroom_dressing/scene.yaml
    - rooms-third/gallery_miniworld/scene.yaml
    - rooms-third/garage_miniworld/scene.yaml
    - rooms-third/kitchen_cottage/scene.yaml
    - rooms-third/kitchen_nook/scene.yaml
    - rooms-third/living_bay/scene.yaml
    - rooms-third/living_snug/scene.yaml
  episodes: {per_room: 5, bin_edges_m: [1.0, 2.0, 3.0], seed: 1}
configs:
  - name: final-way
    group: generalisation
    description: "the second final agent with the map's way; 300 rooms, 12,000 episodes"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 300
    evaluate: [validation-rooms, development-rooms, test-rooms, hand-made-rooms]
    set: [rl.train.episodes=12000, rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4,
          sim.camera.pitch_deg=-45, rl.map_way=true]
  - name: final-second
    group: generalisation
    description: "the second final agent: the goal in its frame, the depth strip, the camera 45 degrees down; 300 rooms, 12,000 episodes"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 300
    evaluate: [validation-rooms, development-rooms, test-rooms, hand-made-rooms]
    set: [rl.train.episodes=12000, rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4, sim.camera.pitch_deg=-45]
  - name: baseline
    group: generalisation
    description: "the default preset's agent on 100 rooms (the goal in world coordinates)"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, development-rooms, test-rooms, hand-made-rooms]
    set: [rl.train.episodes=6000]
  - name: blind
    group: generalisation
    description: "reference: the position and goal without the image, 100 rooms"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, development-rooms, test-rooms, hand-made-rooms]
    set: [rl.train.episodes=6000, rl.inputs=blind]
  - name: oracle
    group: generalisation
    description: "reference: moves that would collide are masked, 100 rooms"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, development-rooms, test-rooms, hand-made-rooms]
    set: [rl.train.episodes=6000, rl.oracle=true]
