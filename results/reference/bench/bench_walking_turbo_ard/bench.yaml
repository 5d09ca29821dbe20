bench: walking_turbo_ard
seeds: [1, 2, 3, 4, 5, 6, 7, 8]
budget:
  max_evaluations: 300
optimizers:
  - label: turbo_rank_design60_ard
    name: turbo
    params: {output_transform: rank, initial_points: 60, kernel: ard}
problems:
  - label: walking_flat_coupled
    type: walking
    runs: 3
    terrain: {type: flat}
    env: {servo_solve: coupled, integrator: {step: 0.001}}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    target: 260
