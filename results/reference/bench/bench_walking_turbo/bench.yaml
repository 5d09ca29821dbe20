bench: walking_turbo
seeds: 3
budget:
  max_evaluations: 300
optimizers:
  - name: turbo
  - name: nlopt:GN_CRS2_LM
problems:
  - label: walking_flat_coupled
    type: walking
    runs: 3
    terrain: {type: flat}
    env: {servo_solve: coupled, integrator: {step: 0.001}}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    target: 260
