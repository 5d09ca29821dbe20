study: cmaes_ramp_heading
seed: 100
threads: 0
output: results/cmaes_ramp_heading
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
  genome:
    - name: Ky
      lower: -3.0
      upper: 3.0
optimizer:
  name: cmaes
  params:
    sigma0: 0.10000000000000001
  start:
    - 296.73165824008487
    - -0.36741133111691515
    - -0.066627093068083065
    - -0.12368188614003994
    - 0.35189106471659581
    - 1.5010149330038183
    - 0.11489488801113831
    - 0.15916998311687125
    - 0.4459192176843752
    - 0.08920484713633374
    - 0
budget:
  max_evaluations: 1500
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10
