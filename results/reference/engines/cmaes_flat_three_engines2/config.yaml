study: cmaes_flat_three_engines2
seed: 302
threads: 2
output: results/cmaes_flat_three_engines2
checkpoint_every: 1
problem:
  type: walking
  runs: 2
  engines:
    - simbody
    - mujoco
    - bullet
  engines_combine: worst
  terrain:
    type: flat
  env:
    servo_solve: coupled
    integrator:
      step: 0.001
    profile: datasheet
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
    - name: Cb
      lower: 0.0
      upper: 1.0
    - name: Eb
      lower: 0.0
      upper: 0.5
    - name: th
      lower: 0.0
      upper: 0.5
    - name: Ky
      lower: 0.0
      upper: 0.5
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 348.55024081373062
    - -0.29907184159454014
    - -0.18669566211157568
    - -0.4886786653597664
    - 0.24438633586448805
    - 1.7459738963715481
    - 0.08628347051043965
    - 0.43764700981942395
    - 0.88474967928750148
    - 0.26029778867413422
    - 0.055072665226225247
    - 0.30409125364173195
    - 0.14213485205953655
    - 0.28847004668043386
budget:
  max_evaluations: 500
  max_generations: 0
  max_wall_seconds: 0
