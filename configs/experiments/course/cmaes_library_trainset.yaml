# The course library trained on a fixed set of 16 random courses (docs/courses.md): run r of
# every evaluation walks the random course of seed 101 + r (12 m, slopes up to 8 degrees,
# segments 0.5-4 m; none of random100's seeds 1-100), the same 16 courses for every candidate,
# so candidates of one generation are ranked on the same ground; the noise still comes from each
# run's seed. Otherwise cmaes_library_random.yaml: the same start (the record,
# cmaes_library_hill_noise), genes, steps and budget, where each run draws its course from its
# seed in 101-1100.
# Run: bin/study run configs/experiments/course/cmaes_library_trainset.yaml
study: cmaes_library_trainset
seed: 311
threads: 1                # results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 16
  terrain: {type: course, random: {seeds: [101, 116], per_run: true}}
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
    - {name: up.Kd, lower: 0.0, upper: 0.025}   # pitch rate gains of the two slope gaits
    - {name: down.Kd, lower: 0.0, upper: 0.025}
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_library_hill_noise.yaml
  params: {sigma0: 0.04}
budget:
  max_evaluations: 96
rescore: {top: 4, runs: 40}
