# Where the MPC's approach jerk comes from: MPPI's update step (the mean moves 98% of the way to the
# particles' weighted mean each control step) against a half step, on 27 held-out handover poses
# (scripts/make_held_out_poses.py scenes/sweeps/held_out; none is a reported scenario), oracle:
#   build/bin/handover sweep --spec scenes/sweeps/held_out_mppi_step.yaml --out results/sweep_held_out_mppi_step
#   scripts/sweep_report.py results/sweep_held_out_mppi_step
# The approach-phase jerk is in each episode's tcp_jerk_by_phase (episodes/ below the output folder).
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
seeds: [1]
perception: oracle
grid:
  mppi.step_size: [0.98, 0.5]
