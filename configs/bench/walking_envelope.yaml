# Cold starts on the 13-gene flat problem (configs/bench/walking_free.yaml) with the amplitude
# bounds cut to what the NAO's motors can follow. A sinusoid of amplitude a and period T peaks at a
# 2 pi / T rad/s; at the slowest period the genome allows (T = 600 ms) the leg pitch motors (no-load
# 6.963 rad/s at the joint, docs/facts/nao_h25.md) follow at most a = 0.665 rad, the hip roll (4.526
# rad/s) 0.432 rad, the shoulder pitch (7.944 rad/s) 0.759 rad. The paper's bounds allow knee
# amplitudes up to 3.1 rad (its own Table 4 gait asks for ~70 rad/s). The cut comes from the
# published motor figures only, not from any optimization result. The target "paper's fitness in <
# 300 evaluations": the GA, CMA-ES and CRS2 and random search, 300 evaluations, 3 seeds, default
# physics as in the other walking benches.
#   bin/study bench configs/bench/walking_envelope.yaml
bench: walking_envelope
seeds: 3
budget:
  max_evaluations: 300
optimizers:
  - label: ga_paper
    name: ga
    params:                 # the paper flat study's GA without its generation cap
      population: 150
      replacement: 0.8
      crossover_probability: 0.9
      blx_alpha: 0.5
      bound_handling: none
      mutation_probability: 0.05
      mutation_stddev: 1.0
      selection: roulette
      scaling_multiplier: 1.2
  - name: cmaes
    params: {restarts: bipop}
  - name: random
  - name: nlopt:GN_CRS2_LM
problems:
  - label: walking_envelope
    type: walking
    env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
    runs: 3
    terrain: {type: flat}
    episode: {control_tick: 0.025, time_limit: 15.0, fall_drop: 0.15}
    noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
    genome:
      - {name: A, lower: -0.665, upper: -0.2}   # paper: [-1, -0.2]
      - {name: B, lower: -0.4, upper: 0.0}      # paper's (within the envelope)
      - {name: C, lower: 0.2, upper: 0.665}     # paper: [0.2, 3.1]
      - {name: Cb, lower: 0.0, upper: 0.665}    # fixed at 0 in the paper
      - {name: Dp, lower: 0.0, upper: 0.759}    # paper: [0, 1]
      - {name: Dn, lower: 0.0, upper: 0.759}    # paper: [0, 1]
      - {name: E, lower: 0.0, upper: 0.432}     # paper: [0, 0.5]
      - {name: Eb, lower: 0.0, upper: 0.432}    # fixed at 0 in the paper
      - {name: th, lower: 0.0, upper: 0.5}      # fixed at 0 in the paper
    target: 260
