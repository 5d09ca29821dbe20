study: turbo_flat
seed: 100
threads: 0
output: results/turbo_flat
checkpoint_every: 1
problem:
  type: walking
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
  env:
    servo_solve: coupled
    integrator:
      step: 0.001
optimizer:
  name: turbo
  params:
    initial_points: 60
    output_transform: "rank"
budget:
  max_evaluations: 300
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10
