# Best 5-degree ramp individual of Villela & Colombini (paper Table 6, T = 235 ms).
# Os = 1.57 and ts = 0 as in paper_table4_flat.yaml (the authors' code values; the table
# prints 0 and 0.5). Hip roll E = -0.136 lies outside the search bounds [0, 0.5]: the authors'
# blend crossover did not clip (docs/facts/implementation-facts.md).
name: paper_table6_ramp
source: "Villela & Colombini, Table 6 (ramp 5 deg), 0.326 m/s"
genes:
  T: 235
  A: -0.675
  B: -0.222
  Oc: -0.176
  C: 1.29
  Oj: 0.572
  tj: 0.127
  Dp: 0.463
  Dn: 0.709
  E: -0.136
  th: 0
  Os: 1.57
  ts: 0
  Or: 0
  Cb: 0
  Eb: 0
problem:
  type: walking
  env: {servo_solve: diagonal, integrator: {step: 0.002}}  # pinned: the diagonal 2 ms physics
  terrain: {type: ramp, ramp_angle_deg: 5}
