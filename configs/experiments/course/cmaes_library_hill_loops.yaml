# The hill library's feedback loops and blend time tuned on 40 course runs per evaluation
# (docs/results/courses.md): with the servo target noise off, cmaes_library_hill_down40's pick
# completes 98 of 100 runs, so its stops are the noise's doing, and the same runs fall on the
# descent whichever down gait walks it. CMA-ES from that pick (split into course_flat_gait,
# course_up_gait and course_down_gait) on the flat gait's pitch, heading and lateral loops, the down
# gait's pitch loop and the blend time, the gaits' shapes kept.
# Run: bin/study run configs/experiments/course/cmaes_library_hill_loops.yaml
study: cmaes_library_hill_loops
seed: 105
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 40
  terrain: {type: course, course: hill}
  library:
    flat: configs/gaits/course_flat_gait.yaml
    up: configs/gaits/course_up_gait.yaml
    down: configs/gaits/course_down_gait.yaml
    switch: {Su: 0.04970175184156001, Sd: 0.05489284087353374, Sf: 0.03689104868715068, Sb: 1.0221228731416345, Sc: 2.225801031146335, Zf: -0.002476695643189919, Zu: 0, Zd: 0.0001642617001690258}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Kp, lower: -2.0, upper: 2.0}       # the flat gait's pitch loop
    - {name: Pr, lower: -0.3, upper: 0.3}       # ... and its pitch reference
    - {name: Ky, lower: -3.0, upper: 3.0}       # ... heading loop
    - {name: Kl, lower: -3.0, upper: 3.0}       # ... pull back to the start line
    - {name: down.Kp, lower: -2.0, upper: 2.0}  # the down gait's pitch loop
    - {name: down.Pr, lower: -0.3, upper: 0.3}
    - {name: Sb, lower: 0.0, upper: 1.5}        # blend time (s)
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_library_hill_down40.yaml
  params: {sigma0: 0.03}
budget:
  max_evaluations: 200
rescore: {top: 10, runs: 40}
