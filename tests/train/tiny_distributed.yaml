# A tiny flat curriculum for the data-parallel tests (tests/train/distributed_*): 2 obstacle-free levels, short
# paths, 4 envs of 8 steps per rank, small networks; an iteration takes well under a second.
base: ../../configs/paper.yaml

terrain:
  N_C: 2
  D_max: 0.0
  rows: 1
  passages:
    first_level: 1
paths:
  n_p: 150
  N_P: 60
  l_min: 2.0
  l_max: 4.0
curriculum:
  init_max_level: 0
terminations:
  episode_length_s: 12.0
ppo:
  num_steps_per_env: 8
  num_mini_batches: 2
  num_learning_epochs: 2
  actor_hidden_dims: [32, 32]
  critic_hidden_dims: [32, 32]
train:
  max_iterations: 200
  save_interval: 1
  distributed_timeout_s: 10.0
num_envs: 4
num_threads: 1
