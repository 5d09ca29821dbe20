# The hill library's flat gait and rate gains tuned under harder servo noise
# (docs/results/courses.md):
# the libraries here complete 86-90% of unseen `hill` runs under the noise they were trained
# with (servo targets 0.005 rad per tick), and 55-75% at 1.5 times it, so at 40 runs per
# evaluation four or five stops decide between candidates, too few to rank them. Trained at 1.5
# times the noise (0.0075), a quarter of the runs stop and the ranking has stops to count; the
# pick is measured at the usual 0.005. From library_hill_pitch_rate: the flat gait's shape,
# posture and pitch loop and the three gaits' Kd.
# Run: bin/study run configs/experiments/course/cmaes_library_hill_noise.yaml
study: cmaes_library_hill_noise
seed: 109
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
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.0075, friction_rel_stddev: 0.05}
  genome:
    - {name: T, lower: 200, upper: 600}         # the flat gait's period (ms) ...
    - {name: A, lower: -1.0, upper: -0.2}       # ... hip pitch amplitudes
    - {name: B, lower: -0.4, upper: 0.0}
    - {name: Oc, lower: -1.0, upper: 0.0}       # ... hip pitch neutral
    - {name: C, lower: 0.0, upper: 3.1}         # ... knee amplitudes
    - {name: Cb, lower: 0.0, upper: 1.0}
    - {name: Oj, lower: 0.0, upper: 2.0}        # ... knee neutral
    - {name: E, lower: 0.0, upper: 0.5}         # ... hip roll amplitudes
    - {name: Eb, lower: 0.0, upper: 0.5}
    - {name: Kp, lower: -2.0, upper: 2.0}       # ... pitch loop
    - {name: Pr, lower: -0.3, upper: 0.3}
    - {name: Oa, lower: -0.3, upper: 0.3}       # ... ankle lean
    - {name: Kd, lower: 0.0, upper: 0.025}      # pitch rate gains of the three gaits
    - {name: up.Kd, lower: 0.0, upper: 0.025}
    - {name: down.Kd, lower: 0.0, upper: 0.025}
optimizer:
  name: cmaes
  start: configs/gaits/library_hill_pitch_rate.yaml
  params: {sigma0: 0.01}
budget:
  max_evaluations: 150
rescore: {top: 10, runs: 40}
