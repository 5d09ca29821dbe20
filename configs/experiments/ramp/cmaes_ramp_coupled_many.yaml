# Stage 5 of the ramp under the servo fidelity fix (coupled servos, 1 ms steps): stage 4's pick
# (configs/experiments/ramp/cmaes_ramp_coupled4.yaml, 0.499 m/s) stops in 4 of 20 unseen runs (drift or falls),
# which 3 runs per evaluation rarely show. CMA-ES from that pick scoring 6 runs of 15 s per
# evaluation, sigma 0.03, 300 evaluations.
# Run: bin/study run configs/experiments/ramp/cmaes_ramp_coupled_many.yaml
study: cmaes_ramp_coupled_many
seed: 100
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  runs: 6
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
optimizer:
  name: cmaes
  start: results/reference/ramp/cmaes_ramp_coupled4/best_rescored.yaml
  params: {sigma0: 0.03}
budget:
  max_evaluations: 300
rescore: {top: 10, runs: 20}
