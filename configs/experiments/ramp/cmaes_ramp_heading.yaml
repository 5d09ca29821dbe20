# Beyond the paper: the ramp gait of configs/experiments/ramp/cmaes_ramp_refine.yaml (121.8; its fresh runs stop
# when they drift 1 m sideways) with the heading loop switched on. Gene Ky steers by step
# length from the torso's mean yaw over the last cycle (docs/environment.md, "Heading loop");
# CMA-ES refines the 10 gait genes and Ky together. Run: bin/study run configs/experiments/ramp/cmaes_ramp_heading.yaml
study: cmaes_ramp_heading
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
    - {name: Ky, lower: -3.0, upper: 3.0}   # either sign: the optimizer finds which steers
optimizer:
  name: cmaes
  start: results/reference/ramp/cmaes_ramp_refine   # its best.yaml (Ky = 0): the initial mean
  params: {sigma0: 0.1}   # a local search (0.3 = the default, global)
budget:
  max_evaluations: 1500
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}
