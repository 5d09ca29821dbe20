study: cmaes_flat_coupled_many
seed: 300
threads: 0
output: results/cmaes_flat_coupled_many_seed300
checkpoint_every: 1
problem:
  type: walking
  runs: 8
  terrain:
    type: flat
  env:
    servo_solve: coupled
    integrator:
      step: 0.001
  episode:
    control_tick: 0.025
    time_limit: 15.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
    - name: Cb
      lower: 0.0
      upper: 1.0
    - name: Eb
      lower: 0.0
      upper: 0.5
    - name: th
      lower: 0.0
      upper: 0.5
    - name: Ky
      lower: 0.0
      upper: 0.5
optimizer:
  name: cmaes
  params:
    sigma0: 0.029999999999999999
  start:
    - 233.87015367152847
    - -0.35375891114107416
    - -0.2245503148238798
    - -0.47575419953378389
    - 0.25698526498914082
    - 1.6525798639262645
    - 0.10357888089356684
    - 0.57308816721480715
    - 0.88792290753555014
    - 0.11785093428431206
    - 0.021004580562330004
    - 0.27989393150197434
    - 0.086371427470311957
    - 0.2892714324781106
budget:
  max_evaluations: 300
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 20
