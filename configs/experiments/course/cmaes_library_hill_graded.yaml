# The gait library optimised on the hill course from the downhill gait (docs/results/courses.md):
# the flat gait is cmaes_downhill_graded (it walks flat ground and 5-degree descents), the up gait
# the ramp record. CMA-ES on the switching rule, the flat gait's heading loop and the up gait's
# posture, amplitudes, period and loops, jointly, so that the two gaits hand over to each other; 4
# course runs of up to 40 s per evaluation, scored along the course.
# Run: bin/study run configs/experiments/course/cmaes_library_hill_graded.yaml
study: cmaes_library_hill_graded
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 4
  terrain: {type: course, course: hill}
  library:
    flat: configs/gaits/cmaes_downhill_graded.yaml
    up: configs/gaits/cmaes_ramp_pitch3.yaml
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Su, lower: 0.0, upper: 0.1}      # rad of sensed slope that starts the up gait
    - {name: Sf, lower: 0.0, upper: 0.08}     # under which the up gait hands back to flat
    - {name: Sb, lower: 0.0, upper: 1.5}      # blend time (s)
    - {name: Sc, lower: 1.0, upper: 3.0}      # cycles the sensed terrain must persist
    - {name: Zf, lower: -0.06, upper: 0.04}   # the flat gait's reading on flat ground
    - {name: Ky, lower: -3.0, upper: 3.0}     # the flat gait's heading loop
    - {name: Kl, lower: -3.0, upper: 3.0}     # ... and its pull back to the start line
    - {name: up.T, lower: 200, upper: 600}
    - {name: up.A, lower: -1.0, upper: -0.2}
    - {name: up.B, lower: -0.4, upper: 0.0}
    - {name: up.Oc, lower: -1.0, upper: 0.0}
    - {name: up.C, lower: 0.2, upper: 3.1}
    - {name: up.Oj, lower: 0.0, upper: 2.0}
    - {name: up.Ky, lower: -3.0, upper: 3.0}
    - {name: up.Cb, lower: 0.0, upper: 1.0}
    - {name: up.Kp, lower: -2.0, upper: 2.0}
    - {name: up.Pr, lower: -0.3, upper: 0.3}
optimizer:
  name: cmaes
  start: configs/gaits/library_hill_graded.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 400
rescore: {top: 5, runs: 10}
