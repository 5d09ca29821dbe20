study: cmaes_ramp_free2
seed: 100
threads: 1
output: results/cmaes_ramp_free2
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
    - name: Cb
      lower: 0.0
      upper: 1.0
    - name: Eb
      lower: 0.0
      upper: 0.5
    - name: th
      lower: 0.0
      upper: 0.5
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 271.0061149757704
    - -0.50903483950079309
    - -0.16490465964118339
    - -0.31982760741025246
    - 0.30414497735889323
    - 1.5625555458929958
    - 0.10056169986202217
    - 0.014617783955915731
    - 0.19124700205487161
    - 0.087023455678040831
    - 0.083234592737274987
    - 0.07836259626960293
    - 0.11534987676281398
    - 0.79466053054093244
budget:
  max_evaluations: 1500
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10
