study: crs2_flat_seed1
seed: 1
threads: 0
output: results/crs2_flat_seed1
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  terrain:
    type: flat
  env:
    servo_solve: coupled
    integrator:
      step: 0.001
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
optimizer:
  name: nlopt:GN_CRS2_LM
  params:
    {}
budget:
  max_evaluations: 1000
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10
