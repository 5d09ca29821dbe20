# The random-course library's down gait for descents up to 8 degrees (docs/results/courses.md):
# cmaes_library_random completes 26 of the 100 random100 courses and most of its unfinished runs
# end on a descent; its down gait was made on 5-degree slopes, random100's go to 8. The graded
# recipe that trained the 5-degree descent (cmaes_downhill_graded.yaml), steeper: flat 2 m, then
# down 5, 6.5 and 8 degrees, then flat, so every metre further down scores. From
# cmaes_library_random, the down gait's period, amplitudes, posture, pitch loop and rate gain and
# the threshold that starts it (10 genes); its flat and up gaits and the other switching genes
# stay. Steps of 3% of each range, 8 runs per evaluation, 100 evaluations.
# Run: bin/study run configs/experiments/course/cmaes_library_steep_descent.yaml
study: cmaes_library_steep_descent
seed: 421
threads: 1                # results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 8
  terrain:
    type: course
    segments: [{length: 2}, {length: 2, angle_deg: -5}, {length: 2, angle_deg: -6.5},
               {length: 3, angle_deg: -8}, {length: 2}]
  library:
    flat: configs/gaits/course_flat_gait_noise.yaml
    up: configs/gaits/course_up_gait.yaml
    down: configs/gaits/course_down_gait.yaml
    switch: {Su: 0.04970175184156001, Sd: 0.05489284087353374, Sf: 0.03689104868715068, Sb: 1.0221228731416345, Sc: 2.225801031146335, Zf: -0.002476695643189919, Zu: 0, Zd: 0.0001642617001690258}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
  episode:
    control_tick: 0.025
    time_limit: 30.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Sd, lower: 0.01, upper: 0.09}      # down below minus this sensed slope (rad)
    - {name: down.T, lower: 200, upper: 600}    # the down gait's period (ms) ...
    - {name: down.A, lower: -1.0, upper: -0.2}  # ... hip and knee amplitudes
    - {name: down.B, lower: -0.4, upper: 0.0}
    - {name: down.Oc, lower: -1.0, upper: 0.0}  # ... hip pitch neutral, knee offset
    - {name: down.Oj, lower: 0.0, upper: 2.0}
    - {name: down.Oa, lower: -0.3, upper: 0.3}  # ... ankle lean
    - {name: down.Kp, lower: -2.0, upper: 2.0}  # ... pitch loop and rate gain
    - {name: down.Pr, lower: -0.3, upper: 0.3}
    - {name: down.Kd, lower: 0.0, upper: 0.025}
    # The start's other genes, which the library files and switch block above do not hold: a
    # fixed gene takes the files' value, not the start's.
    - {name: Su, fixed: 0.05739915831694839}
    - {name: Sf, fixed: 0.0349290502975463}
    - {name: Sb, fixed: 0.8419300721208303}
    - {name: Sc, fixed: 2.320839720249557}
    - {name: up.T, fixed: 238.37504183936113}
    - {name: up.Oc, fixed: -0.5359568430013169}
    - {name: up.Oa, fixed: -0.01726613326061044}
    - {name: up.Kp, fixed: -0.16442225812186084}
    - {name: up.Pr, fixed: -0.09044220533404768}
    - {name: up.Kd, fixed: 0.009527247422321474}
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_library_random.yaml
  params: {sigma0: 0.03}
budget:
  max_evaluations: 100
rescore: {top: 4, runs: 20}
