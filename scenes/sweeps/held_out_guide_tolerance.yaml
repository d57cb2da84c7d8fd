# The branch guide's reach tolerances (its IK's, and the stall watch's "at a goal"): 2 cm and 10 degrees
# against the task's standoff tolerance, 3 cm and 20 degrees (task.standoff_position, standoff_angle_deg),
# on 27 held-out handover poses (scripts/make_held_out_poses.py scenes/sweeps/held_out), oracle:
#   build/bin/handover sweep --spec scenes/sweeps/held_out_guide_tolerance.yaml --out results/sweep_held_out_guide_tolerance
#   scripts/sweep_report.py results/sweep_held_out_guide_tolerance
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
  branch_guide.position_tolerance: [0.02, 0.03]
  branch_guide.angle_tolerance_deg: [10, 20]
