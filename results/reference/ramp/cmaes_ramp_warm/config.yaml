study: cmaes_ramp_warm
seed: 100
threads: 1
output: results/cmaes_ramp_warm
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain:
    type: ramp
    ramp_angle_deg: 5.0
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
    sigma0: 0.10000000000000001
  start:
    - 332.25814181197177
    - -0.3998386808192661
    - -0.052061248777137747
    - 0.0042039470446544325
    - 0.39308929607483017
    - 1.4608875474355787
    - 0.087420904981390643
    - 0.425471651218986
    - 0.51300412582067012
    - 0.18325672376727078
budget:
  max_evaluations: 1500
  max_generations: 0
  max_wall_seconds: 0
