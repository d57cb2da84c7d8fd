# The paper's straight-line cost (weight 30) against none, on the location suite with oracle perception:
#   build/bin/handover sweep --spec scenes/sweeps/straight_line_weight.yaml --out results/sweep_straight_line
#   scripts/sweep_report.py results/sweep_straight_line
scenarios: [{suite: location}]
methods: [mpc]
seeds: [1, 2]
perception: oracle
grid:
  costs.straight_line.weight: [0, 30]
