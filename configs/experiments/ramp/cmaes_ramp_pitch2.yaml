# Stage 2 of configs/experiments/ramp/cmaes_ramp_pitch.yaml: its rescore pick stops in none of 110 unseen ramp
# runs but walks 0.385 m/s (stage 4 of the ramp, its start, 0.45-0.51 m/s with 9 of 60 stopped).
# Can speed come back without the stops? CMA-ES from that pick, 5 runs per evaluation, sigma
# 0.03, 600 evaluations.
# Run: bin/study run configs/experiments/ramp/cmaes_ramp_pitch2.yaml
study: cmaes_ramp_pitch2
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 5                 # 5 runs per evaluation: a lucky 3-run maximum is what the rescore keeps undoing
  terrain: {type: ramp, ramp_angle_deg: 5.0}   # ramp runs also stop on sideways drift or sliding back
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  genome:
    - {name: Oc, lower: -1.0, upper: 0.0}   # [-0.5, 0.0] in the paper
    - {name: Ky, lower: -3.0, upper: 3.0}   # the heading loop, as in cmaes_ramp_heading
    - {name: Cb, lower: 0.0, upper: 1.0}    # knee amplitude, second half-cycle (paper: 0)
    - {name: Eb, lower: 0.0, upper: 0.5}    # hip roll amplitude, second half-cycle (paper: 0)
    - {name: th, lower: 0.0, upper: 0.5}    # hip pitch phase, cycles (paper: 0)
    - {name: Kp, lower: -2.0, upper: 2.0}   # the pitch loop's gain (new; 0 in the start)
    - {name: Pr, lower: -0.3, upper: 0.3}   # its reference pitch (rad)
optimizer:
  name: cmaes
  start: results/reference/ramp/cmaes_ramp_pitch/best_rescored.yaml
  params: {sigma0: 0.03}
budget:
  max_evaluations: 600
rescore: {top: 10, runs: 10}
