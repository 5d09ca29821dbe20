# Robustness stage under the servo fidelity fix (env.servo_solve: coupled, 1 ms steps): CMA-ES
# from configs/experiments/flat/cmaes_flat_coupled.yaml's rescore pick (0.669 m/s; 9/10 long runs to 200 m, the
# failure a fall at 2 s), under random torso pushes as configs/experiments/long-runs/cmaes_flat_robust.yaml (1.5 N std
# per 25 ms tick), 3 runs of 20 s, 300 evaluations. The pick is judged without pushes
# (`bin/study check results/cmaes_flat_coupled_robust --rescored --set noise.push_stddev=0`).
# Run: bin/study run configs/experiments/long-runs/cmaes_flat_coupled_robust.yaml
study: cmaes_flat_coupled_robust
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 20.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05,
          push_stddev: 1.5}
  genome:
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle (paper: 0)
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle (paper: 0)
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase, cycles (paper: 0)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
optimizer:
  name: cmaes
  start: results/reference/flat/cmaes_flat_coupled/best_rescored.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 300
rescore: {top: 10, runs: 10}
