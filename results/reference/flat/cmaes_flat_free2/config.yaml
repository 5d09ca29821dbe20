study: cmaes_flat_free2
seed: 100
threads: 0
output: results/cmaes_flat_free2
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
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 345.39342977622653
    - -0.58848526957538572
    - -0.26820757550897323
    - -0.49758240145865545
    - 0.34354439697498129
    - 1.5008780537241815
    - 0.1742481009316908
    - 0.90053066323375919
    - 0.6145603186179901
    - 0.26381297878098042
    - 0.082740420504134424
    - 0.34883642920658026
    - 0.071306491143731193
budget:
  max_evaluations: 1500
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10
