# configs/experiments/paper/paper_flat_simbody.yaml under the diagonal 2 ms physics: the diagonal
# servo solve at 2 ms steps, which lets a saturated hip run past its motor's no-load speed
# (docs/environment.md, Actuation). Kept so the results made under it reproduce:
# results/reference/paper/paper_flat_diagonal.
# Run: bin/study run configs/experiments/paper/paper_flat_diagonal.yaml
study: paper_flat_diagonal
seed: 100                 # the authors' GAlib seed
threads: 0                # all cores; results do not depend on it
checkpoint_every: 1
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}
  runs: 3                 # each individual walks 3 times; fitness = mean equation-5 score
  terrain: {type: flat}
  episode:
    control_tick: 0.025   # 25 ms: the paper halved V-REP's default 50 ms
    time_limit: 15.0      # 600 ticks
    fall_drop: 0.15       # fall: torso 0.15 m below its highest height so far
  # The paper's 3 runs of one individual differ (V-REP is not deterministic); a small seeded
  # perturbation gives our 3 runs the same role. Magnitudes: docs/environment.md.
  noise: {initial_joint_stddev: 0.01, target_stddev: 0.005, friction_rel_stddev: 0.05}
  # genome: the default is Table 1 with the authors' bounds (GenomeSpec::PaperDefault)
optimizer:
  name: ga                # GAlib's steady-state GA
  params:
    population: 150
    replacement: 0.8      # 120 offspring a generation
    crossover_probability: 0.9
    blx_alpha: 0.5
    bound_handling: none  # GAlib's blend crossover does not clip children
    mutation_probability: 0.05
    mutation_stddev: 1.0
    selection: roulette
    scaling_multiplier: 1.2   # GAlib's default linear scaling
    # The paper evolved "until there were no significant improvements between two subsequent
    # generations" (its flat run stopped after ~11). That was a judgement; measured here, a
    # 1%-for-5-generations rule stops after 6 generations because the noisy best of the first
    # population is rarely beaten early. So the full budget is spent: 20 generations.
    convergence_threshold: 0
budget:
  max_generations: 21     # the initial population + 20 offspring generations: 150 + 20 * 120 = 2550 evaluations at most
# After the run: re-walk the 10 best evaluations 10 times on unseen seeds (study rescore).
rescore: {top: 10, runs: 10}
