study: cmaes_flat
seed: 100
threads: 0
output: results/cmaes_flat
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain:
    type: flat
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
optimizer:
  name: cmaes
  params:
    restarts: "bipop"
budget:
  max_evaluations: 2550
  max_generations: 0
  max_wall_seconds: 0
