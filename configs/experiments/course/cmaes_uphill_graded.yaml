# An uphill gait by a graded course (docs/results/courses.md), as cmaes_downhill_graded.yaml with
# the slopes going up: 2 then 3.5 then 5 degrees. CMA-ES from the flat record, so that it and the
# flat record are near each other and hand over smoothly in a gait library.
# Run: bin/study run configs/experiments/course/cmaes_uphill_graded.yaml
study: cmaes_uphill_graded
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 4
  terrain:
    type: course
    segments: [{length: 1}, {length: 2, angle_deg: 2}, {length: 2, angle_deg: 3.5},
               {length: 3, angle_deg: 5}, {length: 2}]
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 25.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: T, lower: 200, upper: 600}
    - {name: A, lower: -1.0, upper: -0.2}
    - {name: B, lower: -0.4, upper: 0.0}
    - {name: Oc, lower: -1.0, upper: 0.0}
    - {name: C, lower: 0.2, upper: 3.1}
    - {name: Oj, lower: 0.0, upper: 2.0}
    - {name: E, lower: 0.0, upper: 0.5}
    - {name: Ky, lower: -3.0, upper: 3.0}
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: Kp, lower: -2.0, upper: 2.0}
    - {name: Pr, lower: -0.3, upper: 0.3}
    - {name: Oa, lower: -0.3, upper: 0.3}
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_flat_coupled_many.yaml
  params: {sigma0: 0.03}
budget:
  max_evaluations: 1200
rescore: {top: 5, runs: 10}
