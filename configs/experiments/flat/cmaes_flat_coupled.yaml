# How fast can a gait walk once the servo model is fixed? CMA-ES on the paper's flat objective (3
# runs of 15 s, the paper's noise) under the servo fidelity fix (env.servo_solve: coupled, 1 ms
# steps; configs/experiments/paper/paper_flat_simbody.yaml), started from the one committed fast
# gait that survives the fix: the push-trained flat gait (configs/gaits/cmaes_flat_robust.yaml, 0.56
# m/s and no fall at 0.25 ms steps), with its 13 genes and the heading gain free.
# Run: bin/study run configs/experiments/flat/cmaes_flat_coupled.yaml
study: cmaes_flat_coupled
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
  genome:                 # fixed at 0 in the paper
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase (cycles)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_flat_robust.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 800
rescore: {top: 10, runs: 10}
