# The MPI tests' cross-engine study (problem.engines): every evaluation walks Simbody and
# MuJoCo; ranks rebuild it from the resolved settings and must give the threads' files, the
# rescore's (every candidate walked on both engines) included.
study: mpi_engines
seed: 5
threads: 1
problem:
  type: walking
  runs: 2
  engines: [simbody, mujoco]
  engines_combine: mean
  terrain: {type: flat}
  episode: {time_limit: 1.5}
optimizer:
  name: cmaes
  params: {popsize: 6}
budget:
  max_evaluations: 18
rescore: {top: 2, runs: 2}
