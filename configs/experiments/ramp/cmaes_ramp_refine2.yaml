# Beyond the paper, stage 3 of the ramp curriculum: CMA-ES refining configs/experiments/ramp/cmaes_ramp_refine.yaml's
# best (results/reference/ramp/cmaes_ramp_refine), each individual judged on 6 runs instead of 3 (half
# the variance of its fitness, so less luck in the best) for the same 4,500 episodes (750 x 6).
# Run: bin/study run configs/experiments/ramp/cmaes_ramp_refine2.yaml
study: cmaes_ramp_refine2
seed: 100                 # the authors' GAlib seed
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 6                 # fitness = mean equation-5 score of 6 runs (the paper: 3)
  terrain: {type: ramp, ramp_angle_deg: 5.0}   # ramp runs also stop on sideways drift or sliding back
  episode:
    control_tick: 0.025   # 25 ms: the paper halved V-REP's default 50 ms
    time_limit: 15.0      # 600 ticks
    fall_drop: 0.15       # fall: torso 0.15 m below its highest height so far
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
optimizer:
  name: cmaes
  start: results/reference/ramp/cmaes_ramp_refine   # its best.yaml: the initial mean
  params: {sigma0: 0.05}   # a local search around it
budget:
  max_evaluations: 750
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}
