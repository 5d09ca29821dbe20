# The downhill gait as a gait library with itself as the down gait, on its own descent course
# (docs/results/courses.md): every run switches to `down` on the slope and back to `flat` at the
# bottom, and walks as the gait alone does, which shows the switch itself costs nothing:
#   bin/study replay THIS --runs 20 --seed 7
name: library_descent_self_switch
source: "configs/gaits/cmaes_downhill_graded.yaml as both gaits of a library"
library:
  flat: configs/gaits/cmaes_downhill_graded.yaml
  down: configs/gaits/cmaes_downhill_graded.yaml
problem:
  type: walking
  runs: 8
  terrain:
    type: course
    segments: [{length: 1}, {length: 2, angle_deg: -2}, {length: 2, angle_deg: -3.5},
               {length: 3, angle_deg: -5}, {length: 2}]
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode: {control_tick: 0.025, time_limit: 25.0, fall_drop: 0.15}
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
