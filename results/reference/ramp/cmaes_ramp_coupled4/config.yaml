study: cmaes_ramp_coupled4
seed: 100
threads: 0
output: results/cmaes_ramp_coupled4
checkpoint_every: 1
problem:
  type: walking
  runs: 3
  terrain:
    type: ramp
    ramp_angle_deg: 5.0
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
    - name: Oc
      lower: -1.0
      upper: 0.0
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
    - 264.71691873198745
    - -0.33271517316472876
    - -0.25956902852464248
    - -0.59344790480537868
    - 0.33757325980912112
    - 1.7277334140408434
    - 0.094463926192955835
    - 0.33762566238854907
    - 0.97755557161762352
    - 0.20837909660314044
    - 0.073052018165765467
    - 0.22706093864537524
    - 0.21030701418884443
    - 0.64494797854968944
budget:
  max_evaluations: 600
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 10
  runs: 10
