"""Stable-Baselines3's DQN with hindsight replay in a hernav room (docs/python.md).
python sb3_her.py [RUN_DIR [STEPS]]: RUN_DIR holds a trained encoder (make demo: runs/demo)."""
import sys

import hernav
from stable_baselines3 import DQN, HerReplayBuffer

run, steps = (sys.argv[1:] + ["runs/demo"])[0], int((sys.argv[2:] + ["100000"])[0])
env = hernav.GoalEnv("living_room", latents_from=run, standardize_latents=True)  # the encoder's codes
her = dict(n_sampled_goal=4, goal_selection_strategy="future", copy_info_dict=True)
model = DQN("MultiInputPolicy", env, replay_buffer_class=HerReplayBuffer, replay_buffer_kwargs=her,
            learning_rate=1e-3, gamma=0.98, batch_size=32, learning_starts=min(2000, steps // 2),
            exploration_fraction=0.2, verbose=1)
model.learn(total_timesteps=steps)

# Greedy episodes under the thesis's protocol: a collision ends the episode as a failure.
test = hernav.GoalEnv("living_room", latents_from=run, standardize_latents=True, task__collision_ends_episode=True)
successes = 0
for episode in range(100):
    obs, info, done = *test.reset(seed=episode), False
    while not done:
        obs, reward, terminated, truncated, info = test.step(int(model.predict(obs, deterministic=True)[0]))
        done = terminated or truncated
    successes += info["success"]
print(f"greedy success: {successes} of 100 episodes")
