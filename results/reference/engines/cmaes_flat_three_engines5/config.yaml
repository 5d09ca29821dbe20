study: cmaes_flat_three_engines5
seed: 305
threads: 1
output: results/cmaes_flat_three_engines5
checkpoint_every: 1
problem:
  type: walking
  runs: 3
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
    sigma0: 0.080000000000000002
  start:
    - 282.70245207060088
    - -0.25869387405411326
    - -0.20108238025577815
    - -0.5
    - 0.42462908433390473
    - 1.7075918024890133
    - 0.10134515681604725
    - 0.4313914170441101
    - 0.82047951764133698
    - 0.32761971965614423
    - 0.009572141836327824
    - 0.26020176284626084
    - 0.10319086717723258
    - 0.41929831276468627
    - -0.0060809702547627298
    - 0.021297120674511921
    - 0.00016402173516803675
    - -0.010420414161254443
budget:
  max_evaluations: 200
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 8
  runs: 6
