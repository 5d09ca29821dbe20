study: cmaes_flat_three_engines_gait_start2
seed: 307
threads: 2
output: results/cmaes_flat_three_engines_gait_start2
checkpoint_every: 1
problem:
  type: walking
  runs: 4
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
    start_pose: gait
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
    - name: Kp
      lower: -0.5
      upper: 0.5
    - name: Pr
      lower: -0.1
      upper: 0.1
    - name: Kd
      lower: 0.0
      upper: 0.025
    - name: Oa
      lower: -0.1
      upper: 0.1
optimizer:
  name: cmaes
  params:
    sigma0: 0.040000000000000001
  start:
    - 221.73232740159858
    - -0.30445565920793727
    - -0.1615377257024293
    - -0.42463573614736794
    - 0.2454544004324532
    - 1.7325846043920796
    - 0.11245015333985613
    - 0.52880758038836395
    - 0.7565211398859526
    - 0.19838344426198354
    - 0.00020560812588638414
    - 0.26007089495058067
    - 0.052904292775628962
    - 0.38236569882974136
    - -0.15208770693620099
    - -0.019012354718925609
    - 0.005302547787701473
    - 0.016572663990475855
budget:
  max_evaluations: 200
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 8
  runs: 6
