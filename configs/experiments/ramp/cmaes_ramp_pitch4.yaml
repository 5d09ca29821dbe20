# Stage 4 of configs/experiments/ramp/cmaes_ramp_pitch.yaml: stage 3's pick stops in 1 of 110 unseen 15 s ramp
# runs, but 4 of 20 long runs (up to 200 m) stop on the 1 m sideways-drift rule after 150-200 m:
# its heading loop steers on yaw only. Free the lateral gain Kl (the loop steers on yaw + Kl dy,
# back to the start line) and train on 30 s runs, where drift shows: CMA-ES from stage 3's pick,
# 5 runs of 30 s per evaluation, sigma 0.02, 300 evaluations.
# Run: bin/study run configs/experiments/ramp/cmaes_ramp_pitch4.yaml
study: cmaes_ramp_pitch4
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 5                 # 5 runs of 30 s per evaluation
  terrain: {type: ramp, ramp_angle_deg: 5.0}   # ramp runs also stop on sideways drift or sliding back
  env: {servo_solve: coupled, integrator: {step: 0.001}}
  episode:
    control_tick: 0.025
    time_limit: 30.0      # twice the paper's 15 s: drift shows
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
    - {name: Kl, lower: -1.0, upper: 1.0}   # lateral gain of the heading loop (rad per m; 0 in the start)
optimizer:
  name: cmaes
  start: results/reference/ramp/cmaes_ramp_pitch3/best_rescored.yaml
  params: {sigma0: 0.02}
budget:
  max_evaluations: 300
rescore: {top: 10, runs: 10}
