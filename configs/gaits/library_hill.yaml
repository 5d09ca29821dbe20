# A gait library on the hill course (flat 2 m, 5 degrees up 3 m, flat 2 m, 5 degrees down 3 m,
# flat 2 m): the flat record for flat ground, the ramp record (pitch loop) uphill and downhill,
# switched on the sensed slope (the stance foot's pitch) at gait cycle boundaries
# (docs/courses.md):
#   bin/study replay THIS --runs 20 --seed 7
name: library_hill
source: "configs/gaits/cmaes_flat_coupled_many.yaml and cmaes_ramp_pitch3.yaml as a gait library"
library:
  flat: configs/gaits/cmaes_flat_coupled_many.yaml
  up: configs/gaits/cmaes_ramp_pitch3.yaml
  down: configs/gaits/cmaes_ramp_pitch3.yaml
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
