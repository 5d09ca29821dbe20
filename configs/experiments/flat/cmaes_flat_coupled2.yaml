# Stage 2 of configs/experiments/flat/cmaes_flat_coupled.yaml (the servo fidelity fix, 1 ms steps): CMA-ES from
# stage 1's rescore pick (0.669 m/s, 0/10 falls on unseen runs), the hip pitch neutral angle
# Oc widened to [-1, 0] (stage 1's pick sits at -0.49 of its -0.5 bound).
# Run: bin/study run configs/experiments/flat/cmaes_flat_coupled2.yaml
study: cmaes_flat_coupled2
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
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Oc, lower: -1.0, upper: 0.0}   # [-0.5, 0.0] in the paper
    # fixed at 0 in the paper:
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase (cycles)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
optimizer:
  name: cmaes
  start: results/reference/flat/cmaes_flat_coupled/best_rescored.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 800
rescore: {top: 10, runs: 10}
