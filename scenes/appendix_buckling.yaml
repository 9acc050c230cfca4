# The Appendix buckling experiment (P19): a 0.1 m beam of the Sec 3 material, compressed by 25%
# between pinned ends, relaxed to its buckled equilibrium. Reports Fx_N and yR_m2 (Tables 1-2).
name: appendix_buckling
experiment: buckling
buckling:
  compression: 0.25
  nodes: 41
  length_m: 0.1
