# Does a gait optimised in both engines transfer? CMA-ES from the flat record
# (configs/gaits/cmaes_flat_coupled_many.yaml, which falls on MuJoCo after 4-5 s) with
# every evaluation walking the same 2 noisy 15 s runs on Simbody and on MuJoCo (MuJoCo's
# default contact) and scoring the worse engine's mean. Its Simbody-only twin, same seed,
# start, genes and budget: cmaes_flat_simbody_only.yaml. docs/engines.md, "Cross-engine-robust
# optimisation".
# Run: bin/study run configs/experiments/engines/cmaes_flat_both_engines.yaml --threads 1
study: cmaes_flat_both_engines
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco]
  engines_combine: worst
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
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_flat_coupled_many.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 360
