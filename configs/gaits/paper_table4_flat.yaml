# Best flat-floor individual of Villela & Colombini (paper Table 4, T = 295 ms).
# Shoulder neutral Os = 1.57 (arms down) is the authors' code value; Table 4 prints the
# shoulder Theta0 as 0. Shoulder phase ts = 0 is the authors' code value; Table 4 prints 0.5,
# which in the URDF/V-REP sign convention (A < 0, Dp, Dn >= 0) would swing each arm with its
# same-side leg instead of against it. Knee C = 3.29 and hip roll E = -0.0128 lie outside the
# search bounds: the authors' blend crossover did not clip (docs/facts/implementation-facts.md).
name: paper_table4_flat
source: "Villela & Colombini, Table 4 (flat), paper score 260, 0.54 m/s"
genes:
  T: 295
  A: -0.872
  B: -0.117
  Oc: -0.211
  C: 3.29
  Oj: 0.622
  tj: 0.171
  Dp: 0.357
  Dn: 0.307
  E: -0.0128
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  terrain: {type: flat}
