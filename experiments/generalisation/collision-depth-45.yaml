# collision-depth.yaml's ends-5 with the camera pitched 45 degrees down: a row added when
# near-field.yaml's down-45 came in, in a file of its own so that the running screen kept its own.
# Collisions with what the agent sees (issue: generalisation), after the sealed test was opened.
# The near-field screen (near-field.yaml) found most collisions in the hand-made rooms are with
# furniture in the agent's view: it sees it and walks on, because in training a collision costs -1
# and the episode goes on, while every evaluation ends on the first one. This screen trains the
# compass-depth agent under costlier collisions, on the screen's 100 rooms, judged on the
# validation rooms and the nine opened hand-made rooms. From the repository root:
#   hernav experiment experiments/generalisation/collision-depth-45.yaml       (resumable)
base: ../../configs/default.yaml
notes: >-
  The screen's compass-depth agent (the goal in its frame, an 8 x 4 depth strip; 100 generated
  training rooms, 6,000 episodes) trained with a collision that ends the episode at -5 (the
  evaluation's rule), or costs -5 and the episode goes on, and with the first of these and the
  camera pitched 30 degrees down (near-field.yaml's down-30); here, with it 45 degrees down. Every agent plays the validation
  episodes of the screen and the 45 episodes of the nine opened hand-made rooms. Differences to
  compass-depth are paired in tables.py (near-field.yaml's row, the same episodes files).
run_dir: runs/generalisation-collision-45
seeds: 1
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
  - name: down-45-ends-5
    group: generalisation
    description: ends-5 with the camera pitched 45 degrees down
    rules: [hernav]
    train_scenes: generated
    train_rooms: 100
    evaluate: [validation-rooms, development-rooms, bundled-rooms]
    set: [rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4, task.collision_ends_episode=true,
          task.reward.collision=-5, sim.camera.pitch_deg=-45]
