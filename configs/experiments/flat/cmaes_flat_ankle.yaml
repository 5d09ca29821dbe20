# Beyond the paper's gait: an ankle push-off. The paper's ankle only keeps the foot parallel to
# the torso, -(hip pitch + knee); genes Oa, F, Fb, ta add an ankle pitch sinusoid on top
# (docs/study.md, "The walking genome"). CMA-ES from the fastest gait under the servo fidelity
# fix (configs/experiments/flat/cmaes_flat_coupled.yaml's rescore pick, 0.669 m/s, ankle genes 0), on the paper's
# flat objective (3 runs of 15 s, the paper's noise), coupled servos at 1 ms.
# Run: bin/study run configs/experiments/flat/cmaes_flat_ankle.yaml
study: cmaes_flat_ankle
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
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle (paper: 0)
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle (paper: 0)
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase, cycles (paper: 0)
    - {name: Ky, lower: 0.0, upper: 0.5}    # the heading loop's gain
    - {name: Oa, lower: -0.3, upper: 0.3}   # ankle pitch offset (rad, + = toes down)
    - {name: F, lower: -0.5, upper: 0.5}    # ankle pitch amplitude, first half-cycle
    - {name: Fb, lower: -0.5, upper: 0.5}   # ... second half-cycle
    - {name: ta, lower: 0.0, upper: 0.5}    # ankle pitch phase (cycles; the sign of F covers the rest)
optimizer:
  name: cmaes
  start: results/reference/flat/cmaes_flat_coupled/best_rescored.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 800
rescore: {top: 10, runs: 10}
