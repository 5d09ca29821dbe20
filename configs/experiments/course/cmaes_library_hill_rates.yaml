# The hill library's rate terms tuned on 40 course runs per evaluation (docs/results/courses.md):
# the pitch rate gain Kd = 0.01, set by hand in all three gaits of cmaes_library_hill_down40's pick
# (library_hill_pitch_rate), lifts unseen completion from 86.8% to 90.0%; here CMA-ES tunes Kd and
# its sideways twin Kr per gait, in the narrow bounds a hand sweep found (Kd past 0.0125 and |Kr|
# past 0.01 lose runs), the gaits' shapes and switching kept.
# Run: bin/study run configs/experiments/course/cmaes_library_hill_rates.yaml
study: cmaes_library_hill_rates
seed: 107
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
    - {name: Kd, lower: 0.0, upper: 0.025}        # pitch rate gains (rad per rad/s)
    - {name: up.Kd, lower: 0.0, upper: 0.025}
    - {name: down.Kd, lower: 0.0, upper: 0.025}
    - {name: Kr, lower: -0.01, upper: 0.02}       # roll rate gains
    - {name: up.Kr, lower: -0.01, upper: 0.02}
    - {name: down.Kr, lower: -0.01, upper: 0.02}
optimizer:
  name: cmaes
  start: configs/gaits/library_hill_pitch_rate.yaml
  params: {sigma0: 0.2}
budget:
  max_evaluations: 150
rescore: {top: 10, runs: 40}
