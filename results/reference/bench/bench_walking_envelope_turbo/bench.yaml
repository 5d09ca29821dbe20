bench: walking_envelope_turbo
seeds: [1, 2, 3]
budget:
  max_evaluations: 300
optimizers:
  - label: turbo_ard
    name: turbo
    params: {output_transform: rank, initial_points: 60, kernel: ard}
  - label: turbo_isotropic
    name: turbo
    params: {output_transform: rank, initial_points: 60}
  - name: nlopt:GN_CRS2_LM
  - name: cmaes
    params: {restarts: bipop}
problems:
  - label: walking_envelope10
    type: walking
    runs: 3
    terrain: {type: flat}
    env: {servo_solve: coupled, integrator: {step: 0.001}}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    genome:
      - {name: A, lower: -0.665, upper: -0.2}
      - {name: C, lower: 0.2, upper: 0.665}
      - {name: Dp, lower: 0.0, upper: 0.759}
      - {name: Dn, lower: 0.0, upper: 0.759}
      - {name: E, lower: 0.0, upper: 0.432}
    target: 260
