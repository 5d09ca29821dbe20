# Beyond the paper: stage 3 of configs/experiments/ramp/cmaes_ramp_free.yaml: CMA-ES restarted at stage 2's
# rescore pick (results/reference/ramp/cmaes_ramp_free2/best_rescored.yaml) with sigma 0.05,
# 1,500 more evaluations. Run: bin/study run configs/experiments/ramp/cmaes_ramp_free3.yaml
study: cmaes_ramp_free3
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
  genome:
    - {name: Ky, lower: -3.0, upper: 3.0}   # the heading loop, as in cmaes_ramp_heading
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle (paper: 0)
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle (paper: 0)
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase, cycles (paper: 0)
optimizer:
  name: cmaes
  start: results/reference/ramp/cmaes_ramp_free2/best_rescored.yaml   # its rescore pick
  params: {sigma0: 0.05}  # a narrower local search (0.3 = the default, global)
budget:
  max_evaluations: 1500
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}
