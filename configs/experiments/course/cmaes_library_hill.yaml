# The gait library optimised on the hill course (docs/courses.md): CMA-ES on the switching rule
# (thresholds, blend time) and the slope gaits' pitch loops, from
# configs/individuals/library_hill.yaml; 4 course runs of up to 40 s per evaluation, scored along
# the course (10 per metre, + 2 per second left when completed, - 20 for a stop).
# Run: bin/study run configs/experiments/course/cmaes_library_hill.yaml
study: cmaes_library_hill
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 4
  terrain: {type: course, course: hill}
  library:
    flat: configs/individuals/cmaes_flat_coupled_many.yaml
    up: configs/individuals/cmaes_ramp_pitch3.yaml
    down: configs/individuals/cmaes_ramp_pitch3.yaml
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Su, lower: 0.0, upper: 0.08}     # rad of sensed slope that starts the up gait
    - {name: Sd, lower: 0.0, upper: 0.08}     # ... the down gait
    - {name: Sf, lower: 0.0, upper: 0.06}     # under which a slope gait hands back to flat
    - {name: Sb, lower: 0.0, upper: 1.0}      # blend time (s)
    - {name: down.Kp, lower: -2.0, upper: 2.0}
    - {name: down.Pr, lower: -0.3, upper: 0.3}
    - {name: down.Oc, lower: -1.0, upper: 0.0}
optimizer:
  name: cmaes
  start: configs/individuals/library_hill.yaml
  params: {sigma0: 0.02}
budget:
  max_evaluations: 60
rescore: {top: 5, runs: 10}
