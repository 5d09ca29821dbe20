# The 5-degree ramp under the servo fidelity fix (env.servo_solve: coupled, 1 ms steps;
# configs/experiments/paper/paper_flat_simbody.yaml): CMA-ES from the flat gait found under the same
# physics (results/reference/flat/cmaes_flat_coupled/best_rescored.yaml: 0.669 m/s flat; on the ramp
# it drifts sideways out of the lane within 4 s), the heading loop's gain and the paper's fixed
# genes free.
# Run: bin/study run configs/experiments/ramp/cmaes_ramp_coupled.yaml
study: cmaes_ramp_coupled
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
optimizer:
  name: cmaes
  start: results/reference/flat/cmaes_flat_coupled/best_rescored.yaml
  params: {sigma0: 0.1}
budget:
  max_evaluations: 600
rescore: {top: 10, runs: 10}
