# The branch guide's line check and detour by home (line_check, developed on location_banana_right_below
# seed 2) against none, on 27 held-out handover poses (scripts/make_held_out_poses.py scenes/sweeps/held_out), oracle:
#   build/bin/handover sweep --spec scenes/sweeps/held_out_waypoint.yaml --out results/sweep_held_out_waypoint
#   scripts/sweep_report.py results/sweep_held_out_waypoint
scenarios:
  - held_out/held_out_banana_below_1.yaml
  - held_out/held_out_banana_below_2.yaml
  - held_out/held_out_banana_below_3.yaml
  - held_out/held_out_banana_end_1.yaml
  - held_out/held_out_banana_end_2.yaml
  - held_out/held_out_banana_end_3.yaml
  - held_out/held_out_banana_middle_1.yaml
  - held_out/held_out_banana_middle_2.yaml
  - held_out/held_out_banana_middle_3.yaml
  - held_out/held_out_cracker_box_bottom_1.yaml
  - held_out/held_out_cracker_box_bottom_2.yaml
  - held_out/held_out_cracker_box_bottom_3.yaml
  - held_out/held_out_cracker_box_side_1.yaml
  - held_out/held_out_cracker_box_side_2.yaml
  - held_out/held_out_cracker_box_side_3.yaml
  - held_out/held_out_cracker_box_top_1.yaml
  - held_out/held_out_cracker_box_top_2.yaml
  - held_out/held_out_cracker_box_top_3.yaml
  - held_out/held_out_pepper_bottle_base_1.yaml
  - held_out/held_out_pepper_bottle_base_2.yaml
  - held_out/held_out_pepper_bottle_base_3.yaml
  - held_out/held_out_pepper_bottle_cap_1.yaml
  - held_out/held_out_pepper_bottle_cap_2.yaml
  - held_out/held_out_pepper_bottle_cap_3.yaml
  - held_out/held_out_pepper_bottle_lying_1.yaml
  - held_out/held_out_pepper_bottle_lying_2.yaml
  - held_out/held_out_pepper_bottle_lying_3.yaml
methods: [mpc, mpc-goalset]
seeds: [1, 2]
perception: oracle
grid:
  branch_guide.line_check: [false, true]
