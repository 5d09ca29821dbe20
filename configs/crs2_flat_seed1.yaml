# The one cold run that reached the paper's fitness under the default physics, as a study:
# configs/bench/walking_turbo_long.yaml's CRS2 run with seed 1 (the bench and a study seed the
# optimizer and the evaluations the same way), which passed 260 at evaluation 816. As a study
# it keeps best.yaml and rescores the 10 best on unseen runs. ~15 minutes on 2 cores (CRS2
# evaluates one point at a time after its initial population).
# Run: bin/study run configs/crs2_flat_seed1.yaml
study: crs2_flat_seed1
seed: 1
threads: 0
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  terrain: {type: flat}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
optimizer:
  name: nlopt:GN_CRS2_LM
budget:
  max_evaluations: 1000
rescore: {top: 10, runs: 10}
