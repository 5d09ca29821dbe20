# A gait library on the hill course from the downhill gait: cmaes_downhill_graded (flat ground
# and descents) as the flat gait, the ramp record (pitch loop) uphill, switched on the sensed
# slope at gait cycle boundaries (docs/courses.md). The start of
# configs/experiments/course/cmaes_library_hill_graded.yaml:
#   bin/study replay THIS --runs 20 --seed 7
name: library_hill_graded
source: "configs/gaits/cmaes_downhill_graded.yaml and cmaes_ramp_pitch3.yaml as a gait library"
library:
  flat: configs/gaits/cmaes_downhill_graded.yaml
  up: configs/gaits/cmaes_ramp_pitch3.yaml
  switch: {Su: 0.044, Sd: 0.044, Sf: 0.026, Sb: 1.2, Sc: 2, Zf: -0.008, Zu: -0.027, Zd: -0.027}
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
