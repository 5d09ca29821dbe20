# The random-course library with a crest trigger (docs/results/courses.md): cmaes_library_random
# switches down 0.3-0.5 m past a crest, only at a cycle end and after Sc cycles, and falls there;
# with the trigger (genes Sw, Sk, Sg, Sj, docs/courses.md) it leaves the up gait within a cycle
# of the reading's fall. From configs/gaits/library_crest_trigger.yaml (the trigger by hand):
# the trigger's window, level, target and blend, the down switch's threshold, blend and
# confirmation and the down gait's pitch loop and rate gain (10 genes), on a random course per
# run (seeds 101-1100: 12 m, slopes up to 8 degrees, many crests; none of random100's seeds
# 1-100, and not `rolling`), 16 runs per evaluation, steps of 5% of each range.
# Run: bin/study run configs/experiments/course/cmaes_library_crest.yaml
study: cmaes_library_crest
seed: 331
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
    - {name: Sw, lower: 2, upper: 20}           # crest trigger: window (ticks) ...
    - {name: Sk, lower: 0.0, upper: 0.08}       # ... level: leave up under minus this (rad)
    - {name: Sg, lower: 0.0, upper: 1.0}        # ... to flat (< 0.5) or down
    - {name: Sj, lower: 0.02, upper: 1.0}       # ... its blend (s)
    - {name: Sd, lower: 0.01, upper: 0.09}      # down below minus this sensed slope (rad)
    - {name: Sb, lower: 0.05, upper: 1.5}       # blend time (s)
    - {name: Sc, lower: 0.5, upper: 3.49}       # cycles to confirm a switch (rounded)
    - {name: down.Kp, lower: -2.0, upper: 2.0}  # the down gait's pitch loop and rate gain
    - {name: down.Pr, lower: -0.3, upper: 0.3}
    - {name: down.Kd, lower: 0.0, upper: 0.025}
    # The start's other genes, which the library files and switch block above do not hold: a
    # fixed gene takes the files' value, not the start's.
    - {name: Su, fixed: 0.05739915831694839}
    - {name: Sf, fixed: 0.0349290502975463}
    - {name: up.T, fixed: 238.37504183936113}
    - {name: up.Oc, fixed: -0.5359568430013169}
    - {name: up.Oa, fixed: -0.01726613326061044}
    - {name: up.Kp, fixed: -0.16442225812186084}
    - {name: up.Pr, fixed: -0.09044220533404768}
    - {name: up.Kd, fixed: 0.009527247422321474}
    - {name: down.T, fixed: 233.7273800745294}
    - {name: down.Oc, fixed: -0.3788350754621562}
    - {name: down.Oa, fixed: 0.09732139035104809}
optimizer:
  name: cmaes
  start: configs/gaits/library_crest_trigger.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 100
rescore: {top: 4, runs: 40}
