# configs/bench/walking_envelope.yaml (the 13-gene flat problem with motor-envelope amplitude
# bounds, cold starts, default physics) with a budget of 1,500 evaluations for its two best
# optimizers: how many evaluations the paper's 260 takes there.
#   bin/study bench configs/bench/walking_envelope_long.yaml
bench: walking_envelope_long
seeds: 3
budget:
  max_evaluations: 1500
optimizers:
  - name: cmaes
    params: {restarts: bipop}
  - name: nlopt:GN_CRS2_LM
problems:
  - label: walking_envelope
    type: walking
    env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
    runs: 3
    terrain: {type: flat}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    genome:
      - {name: A, lower: -0.665, upper: -0.2}   # paper: [-1, -0.2]
      - {name: B, lower: -0.4, upper: 0.0}      # paper's (within the envelope)
      - {name: C, lower: 0.2, upper: 0.665}     # paper: [0.2, 3.1]
      - {name: Cb, lower: 0.0, upper: 0.665}    # fixed at 0 in the paper
      - {name: Dp, lower: 0.0, upper: 0.759}    # paper: [0, 1]
      - {name: Dn, lower: 0.0, upper: 0.759}    # paper: [0, 1]
      - {name: E, lower: 0.0, upper: 0.432}     # paper: [0, 0.5]
      - {name: Eb, lower: 0.0, upper: 0.432}    # fixed at 0 in the paper
      - {name: th, lower: 0.0, upper: 0.5}      # fixed at 0 in the paper
    target: 260
