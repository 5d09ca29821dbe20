# Beyond the paper: the ramp with a pitch loop. Under the default physics the best ramp gait
# (configs/experiments/ramp/cmaes_ramp_coupled4.yaml's pick, 0.46-0.50 m/s) stops in 4 of 20 unseen runs, most
# where it meets the slope (3.5-4 s in, 1-1.5 m). Genes Kp, Pr add Kp (torso pitch - Pr) to both
# ankle pitch targets (torso pitch filtered over a gait cycle): a robot tipping back as the
# slope begins leans its feet into it. CMA-ES from stage 4's pick with Kp, Pr freed, sigma 0.05,
# 600 evaluations.
# Run: bin/study run configs/experiments/ramp/cmaes_ramp_pitch.yaml
study: cmaes_ramp_pitch
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 3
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
  start: results/reference/ramp/cmaes_ramp_coupled4/best_rescored.yaml
  params: {sigma0: 0.05}
budget:
  max_evaluations: 600
rescore: {top: 10, runs: 10}
