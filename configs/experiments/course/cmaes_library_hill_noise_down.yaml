# The down gait of cmaes_library_hill_noise trained under the same harder servo noise
# (docs/results/courses.md): after the flat gait's turn, most of that library's stops are falls
# 1.0-1.4 m after the switch to the down gait, on `hill` and on `valley`'s first descent. Its
# down gait's shape, posture and loops at 1.5 times the servo target noise (0.0075), on a course
# with a descent both from the start flat and after a climb, 40 runs per evaluation.
# Run: bin/study run configs/experiments/course/cmaes_library_hill_noise_down.yaml
study: cmaes_library_hill_noise_down
seed: 111
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 40
  terrain:
    type: course
    segments: [{length: 2}, {length: 3, angle_deg: -5}, {length: 2}, {length: 3, angle_deg: 5},
               {length: 2}, {length: 3, angle_deg: -5}, {length: 2}]
  library:
    flat: configs/gaits/course_flat_gait_noise.yaml
    up: configs/gaits/course_up_gait.yaml
    down: configs/gaits/course_down_gait.yaml
    switch: {Su: 0.04970175184156001, Sd: 0.05489284087353374, Sf: 0.03689104868715068, Sb: 1.0221228731416345, Sc: 2.225801031146335, Zf: -0.002476695643189919, Zu: 0, Zd: 0.0001642617001690258}
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.0075, friction_rel_stddev: 0.05}
  genome:
    - {name: down.T, lower: 200, upper: 600}    # the down gait's period (ms) ...
    - {name: down.A, lower: -1.0, upper: -0.2}  # ... hip pitch amplitudes
    - {name: down.B, lower: -0.4, upper: 0.0}
    - {name: down.Oc, lower: -1.0, upper: 0.0}  # ... hip pitch neutral
    - {name: down.C, lower: 0.0, upper: 3.1}    # ... knee amplitudes
    - {name: down.Cb, lower: 0.0, upper: 1.0}
    - {name: down.Oj, lower: 0.0, upper: 2.0}   # ... knee neutral
    - {name: down.Kp, lower: -2.0, upper: 2.0}  # ... pitch loop
    - {name: down.Pr, lower: -0.3, upper: 0.3}
    - {name: down.Oa, lower: -0.3, upper: 0.3}  # ... ankle lean
    - {name: down.Kd, lower: 0.0, upper: 0.025} # ... pitch rate gain
    - {name: up.Kd, lower: 0.0, upper: 0.025}   # the up gait's (its file has none)
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_library_hill_noise.yaml
  params: {sigma0: 0.01}
budget:
  max_evaluations: 120
rescore: {top: 10, runs: 40}
