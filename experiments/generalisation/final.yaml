# The final agent of the generalisation study and its sealed test (issue: generalisation). The
# levers were chosen on the validation rooms by the screen (config.yaml, README.md): the goal in the
# agent's frame and the depth strip. This file trains the final agent on 300 generated rooms and
# the reference rows on the screen's 100, then plays every row on the same episodes files: the
# validation rooms, the four bundled development rooms, and, once, the sealed test sets (200
# generated rooms of seed 4, and the hand-made rooms of rooms/). From the repository root:
#   hernav experiment experiments/generalisation/final.yaml --shared-only   (draws the episodes files)
#   hernav experiment experiments/generalisation/final.yaml --open-test-set
base: ../../configs/default.yaml
notes: >-
  The final agent (the goal in its own frame and an 8 x 4 depth strip, 300 training rooms, 12,000
  episodes) against the reference rows of the screen (100 rooms, 6,000 episodes): the default
  preset's agent (baseline), blind and oracle. The same frozen autoencoder as the screen (80 rooms
  of seed 1). Intervals: two-level bootstrap over rooms and seeds; differences are paired, to the
  first row.
run_dir: runs/generalisation-final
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
  test: {seed: 4, rooms: 200}
  hand_made:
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
  - name: baseline
    group: generalisation
    description: "the default preset's agent on 100 rooms (the goal in world coordinates)"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, test-rooms, hand-made-rooms, bundled-rooms]
    set: [rl.train.episodes=6000]
  - name: final
    group: generalisation
    description: "the final agent: the goal in its frame and the depth strip, 300 rooms, 12,000 episodes"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 300
    evaluate: [validation-rooms, test-rooms, hand-made-rooms, bundled-rooms]
    set: [rl.train.episodes=12000, rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4]
  - name: blind
    group: generalisation
    description: "reference: the position and goal without the image, 100 rooms"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, test-rooms, hand-made-rooms, bundled-rooms]
    set: [rl.train.episodes=6000, rl.inputs=blind]
  - name: oracle
    group: generalisation
    description: "reference: moves that would collide are masked, 100 rooms"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, test-rooms, hand-made-rooms, bundled-rooms]
    set: [rl.train.episodes=6000, rl.oracle=true]
