# Beyond the paper: the 5-degree ramp problem (configs/experiments/paper/paper_ramp_simbody.yaml)
# solved by CMA-ES started from the paper-GA flat best
# (results/reference/paper/paper_flat_diagonal), a curriculum instead of a random start. Cold starts
# (GA 34.8, CMA-ES 30.6) never found a gait that survives the slope.
# Run: bin/study run configs/experiments/ramp/cmaes_ramp_warm.yaml
study: cmaes_ramp_warm
seed: 100                 # the authors' GAlib seed
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3                 # each individual walks 3 times; fitness = mean equation-5 score
  terrain: {type: ramp, ramp_angle_deg: 5.0}   # ramp runs also stop on sideways drift or sliding back
  episode:
    control_tick: 0.025   # 25 ms: the paper halved V-REP's default 50 ms
    time_limit: 15.0      # 600 ticks
    fall_drop: 0.15       # fall: torso 0.15 m below its highest height so far
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
optimizer:
  name: cmaes
  start: results/reference/paper/paper_flat_diagonal   # its best.yaml: the initial mean
  params: {sigma0: 0.1}   # a local search around the flat gait (0.3 = the default, global)
budget:
  max_evaluations: 1500
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}
