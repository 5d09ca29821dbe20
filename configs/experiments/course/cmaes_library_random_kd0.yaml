# The course library trained on random courses (docs/results/courses.md): every run of every
# evaluation walks its own random course (12 m, slopes up to 8 degrees, segments 0.5-4 m), of a
# seed in 101-1100 drawn from the run's seed (docs/courses.md), so no course of the random100
# set (seeds 1-100) is trained on. The record, cmaes_library_hill_noise, was made on 5-degree
# slopes and completes 3 of the 71 random100 courses whose steepest slope is 6-8 degrees. From
# it: the up and down gaits' posture (hip pitch neutral, ankle lean), pitch loop and period and
# the switching thresholds, blend and confirmation.
# The up and down gaits' pitch rate gains (up.Kd, down.Kd) are not free here, so they are the
# gait files' 0, not the record's 0.010: the search starts from the record without its rate
# term in those two gaits (cmaes_library_random frees them).
# Run: bin/study run configs/experiments/course/cmaes_library_random_kd0.yaml
study: cmaes_library_random_kd0
seed: 307
threads: 1                # results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 16
  terrain: {type: course, random: {seeds: [101, 1100]}}
  library:
    flat: configs/gaits/course_flat_gait_noise.yaml
    up: configs/gaits/course_up_gait.yaml
    down: configs/gaits/course_down_gait.yaml
    switch: {Su: 0.04970175184156001, Sd: 0.05489284087353374, Sf: 0.03689104868715068, Sb: 1.0221228731416345, Sc: 2.225801031146335, Zf: -0.002476695643189919, Zu: 0, Zd: 0.0001642617001690258}
  env: {servo_solve: coupled, integrator: {step: 0.001}, profile: datasheet}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Su, lower: 0.02, upper: 0.09}      # up above this sensed slope (rad)
    - {name: Sd, lower: 0.01, upper: 0.09}      # down below minus this
    - {name: Sf, lower: 0.005, upper: 0.05}     # back to flat under this magnitude
    - {name: Sb, lower: 0.05, upper: 1.5}       # blend time (s)
    - {name: Sc, lower: 0.5, upper: 3.49}       # cycles to confirm a switch (rounded)
    - {name: up.T, lower: 200, upper: 600}      # the up gait's period (ms) ...
    - {name: up.Oc, lower: -1.0, upper: 0.0}    # ... hip pitch neutral
    - {name: up.Oa, lower: -0.3, upper: 0.3}    # ... ankle lean
    - {name: up.Kp, lower: -2.0, upper: 2.0}    # ... pitch loop
    - {name: up.Pr, lower: -0.3, upper: 0.3}
    - {name: down.T, lower: 200, upper: 600}    # the same for the down gait
    - {name: down.Oc, lower: -1.0, upper: 0.0}
    - {name: down.Oa, lower: -0.3, upper: 0.3}
    - {name: down.Kp, lower: -2.0, upper: 2.0}
    - {name: down.Pr, lower: -0.3, upper: 0.3}
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_library_hill_noise.yaml
  params: {sigma0: 0.02}
budget:
  max_evaluations: 96
rescore: {top: 4, runs: 40}
