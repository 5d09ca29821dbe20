study: cmaes_library_hill_refine
seed: 101
threads: 2
output: results/cmaes_library_hill_refine
checkpoint_every: 1
problem:
  type: walking
  runs: 6
  terrain:
    type: course
    course: hill
  library:
    flat: configs/gaits/cmaes_downhill_graded.yaml
    up: configs/gaits/cmaes_ramp_pitch3.yaml
  env:
    servo_solve: coupled
    integrator:
      step: 0.001
    profile: datasheet
  episode:
    control_tick: 0.025
    time_limit: 40.0
    fall_drop: 0.15
  noise:
    initial_joint_stddev: 0.01
    target_stddev: 0.005
    friction_rel_stddev: 0.05
  genome:
    - name: Su
      lower: 0.0
      upper: 0.1
    - name: Sf
      lower: 0.0
      upper: 0.08
    - name: Sb
      lower: 0.0
      upper: 1.5
    - name: Sc
      lower: 1.0
      upper: 3.0
    - name: Zf
      lower: -0.06
      upper: 0.04
    - name: Oc
      lower: -1.0
      upper: 0.0
    - name: Ky
      lower: -3.0
      upper: 3.0
    - name: Kl
      lower: -3.0
      upper: 3.0
    - name: Kp
      lower: -2.0
      upper: 2.0
    - name: Pr
      lower: -0.3
      upper: 0.3
    - name: Oa
      lower: -0.3
      upper: 0.3
    - name: up.T
      lower: 200
      upper: 600
    - name: up.A
      lower: -1.0
      upper: -0.2
    - name: up.B
      lower: -0.4
      upper: 0.0
    - name: up.Oc
      lower: -1.0
      upper: 0.0
    - name: up.C
      lower: 0.0
      upper: 3.1
    - name: up.Oj
      lower: 0.0
      upper: 2.0
    - name: up.Ky
      lower: -3.0
      upper: 3.0
    - name: up.Cb
      lower: 0.0
      upper: 1.0
    - name: up.Kp
      lower: -2.0
      upper: 2.0
    - name: up.Pr
      lower: -0.3
      upper: 0.3
optimizer:
  name: cmaes
  params:
    sigma0: 0.029999999999999999
  start:
    - -0.40144909345104662
    - 0.34481588102877314
    - 0.12536101738264271
    - 0.10486225506332048
    - -0.017081753654023035
    - 0.053133496885554243
    - 238.97216966744719
    - -0.33867769903231004
    - -0.23037894193322578
    - -0.55933401730945653
    - 0.20000000000000001
    - 1.7496059342267591
    - 0.23439902491796355
    - 1.132853221301362
    - -0.27258997550561137
    - -0.1205142555004145
    - 0.046409121520988965
    - 0.035929770131588067
    - 0.97124748579901654
    - 2.1969566157621827
    - -0.0013673897099752419
budget:
  max_evaluations: 480
  max_generations: 0
  max_wall_seconds: 0
rescore:
  top: 5
  runs: 10
