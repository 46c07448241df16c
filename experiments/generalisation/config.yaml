# Navigation in rooms never seen (issue: generalisation): screen one lever at a time on 100
# generated training rooms, each agent measured on the same episodes of 100 validation rooms and
# of the four hand-made rooms of scenes/ (now development rooms). The sealed test rooms (seed 4,
# 200 rooms) are opened once, at the end, with --open-test-set; no configuration here evaluates
# them. From the repository root:
#   hernav experiment experiments/generalisation/config.yaml          (resumable; shards: docs/experiments.md)
# README.md beside this file holds the protocol and the results so far.
base: ../../configs/default.yaml
notes: >-
  Screen of the levers on 100 generated training rooms (seed 2, the four categories in turn), 6,000
  episodes each, on the default preset's agent (PCA-started autoencoder, 64 principal components,
  LSTM 64, dense 128; hernav's collision rule, shaped reward, HER future). One frozen autoencoder
  for all, trained on 80 other generated rooms (seed 1). Every agent plays the same 500 episodes of
  100 validation rooms (seed 3; 5 per room, geodesic bins from 1 m) and 20 of the four hand-made
  rooms. Intervals: two-level bootstrap over rooms and seeds; differences are paired, to the first
  row.
run_dir: runs/generalisation-v2
seeds: 3
shared:
  # The autoencoder's rooms: 20 per category from generator seed 1, and 2 per category after them
  # for its own test PSNR. No agent trains or is evaluated on any of them.
  - dataset.generated.seed=1
  - dataset.generated.train_per_category=20
  - dataset.generated.test_per_category=2
  # The bundled living room is a development room here, so the autoencoder does not see it.
  - dataset.include_sim_scenes=false
  - sim.pose_cache=false
  - threads=1
  - rl.train.episodes=6000
  - rl.train.eval_every=2000
  - rl.train.checkpoint_every=500
rules:
  thesis: [task.collision_ends_episode=true, rl.her.strategy=thesis]
  hernav: [task.collision_ends_episode=false, rl.her.strategy=future]
generated_rooms: {seed: 2}
room_sets:
  validation: {seed: 3, rooms: 100}
  test: {seed: 4, rooms: 200}
  episodes: {per_room: 5, bin_edges_m: [1.0, 2.0, 3.0], seed: 1}
configs:
  - name: baseline
    group: generalisation
    description: the default preset's agent on 100 rooms (goal in world coordinates)
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
  - name: compass
    group: generalisation
    description: the goal in the agent's frame (distance, bearing, heading)
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.goal_frame=agent]
  - name: geodesic
    group: generalisation
    description: the shaped reward measures closer and farther along the floor (geodesic)
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [task.reward.distance=geodesic]
  - name: collision-ends-5
    group: generalisation
    description: a collision ends the episode at -5
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [task.collision_ends_episode=true, task.reward.collision=-5]
  - name: epsilon-half
    group: generalisation
    description: epsilon reaches its floor at half of the run (not at episode ~690)
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.epsilon.floor_at=0.5]
  # Reference rows: what vision adds, and an upper bound for perfect obstacle perception.
  - name: blind
    group: generalisation
    description: "reference: the position and goal without the image"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.inputs=blind]
  - name: oracle
    group: generalisation
    description: "reference: moves that would collide are masked (perfect obstacle perception)"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.oracle=true]
  - name: collision-ends-1
    group: generalisation
    description: trained under the evaluation's rule, a collision ends the episode at -1
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [task.collision_ends_episode=true, task.reward.collision=-1]
  - name: collision-ends-10
    group: generalisation
    description: a collision ends the episode at -10
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [task.collision_ends_episode=true, task.reward.collision=-10]
  - name: collision-costs-5
    group: generalisation
    description: a collision costs -5 and the episode goes on
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [task.reward.collision=-5]
  # The levers that helped alone, together, and the whole minus each of them.
  - name: full
    group: generalisation
    description: compass, trained under the evaluation's rule at -5, epsilon to half the run, geodesic shaping
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.goal_frame=agent, task.collision_ends_episode=true, task.reward.collision=-5, rl.epsilon.floor_at=0.5,
          task.reward.distance=geodesic]
  - name: full-minus-compass
    group: generalisation
    description: the full agent with the goal in world coordinates
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [task.collision_ends_episode=true, task.reward.collision=-5, rl.epsilon.floor_at=0.5,
          task.reward.distance=geodesic]
  - name: full-minus-collision-rule
    group: generalisation
    description: the full agent trained with collisions not ending the episode (-1)
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.goal_frame=agent, rl.epsilon.floor_at=0.5, task.reward.distance=geodesic]
  - name: full-minus-epsilon
    group: generalisation
    description: the full agent with the preset's epsilon schedule
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.goal_frame=agent, task.collision_ends_episode=true, task.reward.collision=-5,
          task.reward.distance=geodesic]
  - name: full-minus-geodesic
    group: generalisation
    description: the full agent with straight-line shaping
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.goal_frame=agent, task.collision_ends_episode=true, task.reward.collision=-5, rl.epsilon.floor_at=0.5]
  # Depth to the agent: the camera's depth pooled into 8 x 4 blocks (nearest surface per block).
  - name: depth
    group: generalisation
    description: a depth strip after the image code (8 x 4 blocks, clipped at 2 m)
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.depth_strip.columns=8, rl.depth_strip.rows=4]
  - name: compass-depth
    group: generalisation
    description: the goal in the agent's frame and the depth strip
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4]
  - name: compass-depth-stop
    group: generalisation
    description: "compass + depth with a STOP action: success only by stopping within the distance (Habitat's rule)"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4, task.stop_action=true]
  - name: full-depth
    group: generalisation
    description: the full agent and the depth strip
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, bundled-rooms]
    set: [rl.goal_frame=agent, task.collision_ends_episode=true, task.reward.collision=-5, rl.epsilon.floor_at=0.5,
          task.reward.distance=geodesic, rl.depth_strip.columns=8, rl.depth_strip.rows=4]
