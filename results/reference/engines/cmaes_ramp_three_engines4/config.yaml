study: cmaes_ramp_three_engines4
seed: 313
threads: 1
output: results/cmaes_ramp_three_engines4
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
    type: ramp
    ramp_angle_deg: 5.0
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
    - name: T
      lower: 200
      upper: 600
    - name: A
      lower: -1.0
      upper: -0.1
    - name: Oc
      lower: -1.0
      upper: 0.0
    - name: Ky
      lower: 0.0
      upper: 1.0
    - name: Kp
      lower: -0.5
      upper: 0.5
    - name: Pr
      lower: -0.1
      upper: 0.1
    - name: Oa
      lower: -0.1
      upper: 0.1
optimizer:
  name: cmaes
  params:
    sigma0: 0.040000000000000001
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
    - 0.41929831276468627
    - -0.0060809702547627298
    - 0.021297120674511921
    - -0.010420414161254443
budget:
  max_evaluations: 200
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 6
  runs: 6
