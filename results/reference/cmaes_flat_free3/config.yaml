study: cmaes_flat_free3
seed: 100
threads: 0
output: results/cmaes_flat_free3
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the physics of sessions 1-6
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
    - name: Ky
      lower: -3.0
      upper: 3.0
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 339.42783696739718
    - -0.54567504531591726
    - -0.27924917010321459
    - -0.47608394646578855
    - 0.20176081531033591
    - 1.498077124428111
    - 0.14866492644241533
    - 0.93099993791584545
    - 0.51226894386686939
    - 0.22185987664035026
    - 0.069681061450093257
    - 0.40266464470506552
    - 0.10021815374915091
    - 0
budget:
  max_evaluations: 1500
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10
