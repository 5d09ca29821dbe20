# The hill course's gait library with a down gait: the flat and up gaits of
# configs/experiments/course/cmaes_library_hill_reliable.yaml's rescore pick (course_flat_gait,
# course_up_gait) and, as the down gait, a copy of the flat one: the start of
# configs/experiments/course/cmaes_library_hill_down.yaml (docs/courses.md).
#   bin/study replay THIS --runs 20 --seed 7
name: library_hill_three
source: "the rescore pick of results/cmaes_library_hill_reliable split into its gaits, the flat gait also as the down gait"
library:
  flat: configs/gaits/course_flat_gait.yaml
  up: configs/gaits/course_up_gait.yaml
  down: configs/gaits/course_flat_gait.yaml
  switch: {Su: 0.04970175184156001, Sd: 0.044, Sf: 0.03689104868715068, Sb: 1.0221228731416345, Sc: 2.225801031146335, Zf: -0.002476695643189919, Zu: 0, Zd: 0}
problem:
  type: walking
  runs: 20
  terrain: {type: course, course: hill}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
