# Beyond the paper: the robust flat gait (results/reference/flat/cmaes_flat_refine: no fall in 10
# fresh runs, but its long runs wander in circles, so only 2 of 10 get 200 m from the start)
# with the heading loop switched on: gene Ky steers by step length from the torso's mean yaw
# over the last cycle (docs/study.md, "The walking genome"). CMA-ES refines the 10 gait genes
# and Ky together. Run: bin/study run configs/experiments/flat/cmaes_flat_heading.yaml
study: cmaes_flat_heading
seed: 100                 # the authors' GAlib seed
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3                 # each individual walks 3 times; fitness = mean equation-5 score
  terrain: {type: flat}
  episode:
    control_tick: 0.025   # 25 ms: the paper halved V-REP's default 50 ms
    time_limit: 15.0      # 600 ticks
    fall_drop: 0.15       # fall: torso 0.15 m below its highest height so far
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}   # either sign: the optimizer finds which steers
optimizer:
  name: cmaes
  start: results/reference/flat/cmaes_flat_refine   # its best.yaml (Ky = 0): the initial mean
  params: {sigma0: 0.05}  # a local search (0.3 = the default, global)
budget:
  max_evaluations: 1500
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}
