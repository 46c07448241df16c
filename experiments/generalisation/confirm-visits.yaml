# Seeds 2 and 3 of visit-memory.yaml's final-visits (the second final agent with the visit
# memory), to pair seed by seed with the second final agent's seeds 2 and 3 (confirm-second.yaml)
# on the validation and development rooms. Seed 1 is visit-memory.yaml's own run, copied into the
# run folder, not trained again, and moved out before the report. The rest as visit-memory.yaml:
#
# A memory of where the agent has been (issue: generalisation), after the second sealed test. The
# second final agent missed the hand-made target on the new rooms mostly by time-outs: it walks in
# loops round furniture it cannot pass, as the oracle (which cannot collide) does too. The LSTM
# remembers a few steps; the visit memory (rl.visit_memory, docs/task.md) tells it how often this
# episode was in its cell and entered each neighbouring cell. Both hand-made sets are opened now:
# choices are made on the validation rooms, the nine development rooms of rooms/ and the second
# test's ten rooms (played with `hernav eval --episodes-file`, README "Reproduce"). From the
# repository root:
#   hernav experiment experiments/generalisation/confirm-visits.yaml --shard 1/2 &   (and 2/2 beside it)
base: ../../configs/default.yaml
notes: >-
  The second final agent with the visit memory (the goal in its frame, an 8 x 4 depth strip, the
  camera pitched 45 degrees down, rl.visit_memory; 300 generated training rooms, 12,000 episodes)
  over seeds, on the validation and development rooms. Intervals: two-level bootstrap over rooms
  and seeds.
run_dir: runs/generalisation-confirm-visits
seeds: 3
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
  - name: final-visits
    group: generalisation
    description: "the second final agent with the visit memory; 300 rooms, 12,000 episodes"
    rules: [hernav]
    train_scenes: generated
    train_rooms: 300
    evaluate: [validation-rooms, development-rooms]
    set: [rl.train.episodes=12000, rl.goal_frame=agent, rl.depth_strip.columns=8, rl.depth_strip.rows=4,
          sim.camera.pitch_deg=-45, rl.visit_memory=true]
