# The hill library's down gait and its switching genes tuned on 40 course runs per evaluation
# instead of 8 (docs/results/courses.md): at 8 runs the noise between runs exceeds the differences
# between candidates, and every study's best scored ~30 points lower on unseen runs. CMA-ES
# from cmaes_library_hill_down's pick, on the same genes, with a smaller step.
# Run: bin/study run configs/experiments/course/cmaes_library_hill_down40.yaml
study: cmaes_library_hill_down40
seed: 104
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 40
  terrain: {type: course, course: hill}
  library:
    flat: configs/gaits/course_flat_gait.yaml
    up: configs/gaits/course_up_gait.yaml
    down: configs/gaits/course_flat_gait.yaml
    switch: {Su: 0.04970175184156001, Sd: 0.044, Sf: 0.03689104868715068, Sb: 1.0221228731416345, Sc: 2.225801031146335, Zf: -0.002476695643189919, Zu: 0, Zd: 0}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Sd, lower: 0.0, upper: 0.1}      # rad of sensed downhill that starts the down gait
    - {name: Zd, lower: -0.06, upper: 0.04}   # the down gait's reading on flat ground
    - {name: down.T, lower: 200, upper: 600}
    - {name: down.A, lower: -1.0, upper: -0.2}
    - {name: down.B, lower: -0.4, upper: 0.0}
    - {name: down.Oc, lower: -1.0, upper: 0.0}
    - {name: down.C, lower: 0.0, upper: 3.1}
    - {name: down.Oj, lower: 0.0, upper: 2.0}
    - {name: down.Ky, lower: -3.0, upper: 3.0}
    - {name: down.Cb, lower: 0.0, upper: 1.0}
    - {name: down.Kp, lower: -2.0, upper: 2.0}
    - {name: down.Pr, lower: -0.3, upper: 0.3}
    - {name: down.Oa, lower: -0.3, upper: 0.3}
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_library_hill_down.yaml
  params: {sigma0: 0.02}
budget:
  max_evaluations: 300
rescore: {top: 10, runs: 40}
