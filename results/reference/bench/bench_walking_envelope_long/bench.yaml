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
      - {name: A, lower: -0.665, upper: -0.2}
      - {name: B, lower: -0.4, upper: 0.0}
      - {name: C, lower: 0.2, upper: 0.665}
      - {name: Cb, lower: 0.0, upper: 0.665}
      - {name: Dp, lower: 0.0, upper: 0.759}
      - {name: Dn, lower: 0.0, upper: 0.759}
      - {name: E, lower: 0.0, upper: 0.432}
      - {name: Eb, lower: 0.0, upper: 0.432}
      - {name: th, lower: 0.0, upper: 0.5}
    target: 260
