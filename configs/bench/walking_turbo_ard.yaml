# turbo with an ARD kernel (one GP length scale per gene, the trust region stretched
# along them, as in TuRBO) against the isotropic best of walking_turbo*.yaml (rank-transformed
# scores, 60-point design), the paper's flat problem under the default physics, 300 evaluations,
# target 260, the same 8 seeds.
#   bin/study bench configs/bench/walking_turbo_ard.yaml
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
