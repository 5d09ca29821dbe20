# A second round of cmaes_library_rolling_crest from its pick (which walks over the first crest
# of `rolling` and falls past the second, a 5-degree descent), at half its steps, with the down
# gait's pitch loop (down.Kp, down.Pr) freed as well.
# Run: bin/study run configs/experiments/course/cmaes_library_rolling_crest2.yaml
study: cmaes_library_rolling_crest2
seed: 223
threads: 2                # results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 6
  terrain: {type: course, course: rolling}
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
    - {name: St, lower: 0.0, upper: 3.0}        # slope ahead: gain on the reading's change
    - {name: Sl, lower: 0.0, upper: 3.49}       # cycles to confirm leaving a slope gait (0: Sc)
    - {name: Ss, lower: 0.0, upper: 2.49}       # cycle ends not read after a switch
    - {name: Kd, lower: 0.0, upper: 0.025}      # pitch rate gains of the three gaits
    - {name: up.Kd, lower: 0.0, upper: 0.025}
    - {name: down.Kd, lower: 0.0, upper: 0.025}
    - {name: down.Kp, lower: -2.0, upper: 2.0}  # the down gait's pitch loop
    - {name: down.Pr, lower: -0.3, upper: 0.3}
optimizer:
  name: cmaes
  start: configs/gaits/cmaes_library_rolling_crest.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 66
rescore: {top: 3, runs: 20}
