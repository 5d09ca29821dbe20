study: cmaes_ramp_free3
seed: 100
threads: 0
output: results/cmaes_ramp_free3
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  runs: 3
  terrain:
    type: ramp
    ramp_angle_deg: 5.0
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
    - name: Ky
      lower: -3.0
      upper: 3.0
    - name: Cb
      lower: 0.0
      upper: 1.0
    - name: Eb
      lower: 0.0
      upper: 0.5
    - name: th
      lower: 0.0
      upper: 0.5
optimizer:
  name: cmaes
  params:
    sigma0: 0.050000000000000003
  start:
    - 242.30987172541899
    - -0.398368152819782
    - -0.1971250421156297
    - -0.20360534147276987
    - 0.26635820823329842
    - 1.4655686487692097
    - 0.11906861125015639
    - 0.14158278235340158
    - 0.20210898549152037
    - 0.072429770919555728
    - 0.13350022323680547
    - 0.15228862057955164
    - 0.14878108496523748
    - 0.71573748054602948
budget:
  max_evaluations: 1500
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10
