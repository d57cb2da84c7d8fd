"""The numbers the paper states in its text and Table I (Yang et al., ICRA 2022); its figures' bars have no
numbers in the text and are not guessed here."""

# Location suite (section "Handover Location"): success (fraction), approach and total time (s).
LOCATION = {
    "yang2021": {"success": 0.857, "approach": 11.5, "total": 13.3},
    "mpc": {"success": 0.883, "approach": 7.1, "total": 7.9},
}

# The paper's claims about differences, as (suite, a, b, figure, value): figure of a minus figure of b.
CLAIMS = [
    ("location", "mpc", "yang2021", "success", 0.883 - 0.857),
    ("location", "mpc", "yang2021", "approach", 7.1 - 11.5),
    ("location", "mpc", "yang2021", "total", 7.9 - 13.3),
    # "It improves the approach time of [Yang et al.] by two seconds and also improves the success rate of MPC by 7.5%"
    ("location", "yang2021-r", "yang2021", "approach", -2.0),
    ("location", "mpc-r", "mpc", "success", 0.075),
]

# Rotation suite: the text states directions only.
ROTATION_CLAIMS = [
    "all MPC-based systems have lower approach and total time than yang2021",
    "mpc-goalset has the lowest approach time of the successful handovers, and a reduced success rate",
    "the reachability model lowers yang2021's approach time at a similar success rate, and raises mpc's success rate",
]

# Motion metrics: the text states directions only.
MOTION_CLAIMS = [
    "the MPC-based methods have more consistent velocity and acceleration than yang2021",
    "the MPC-based methods have less jerk than yang2021; mpc-goalset the least",
]

# HandoverSim's published row for Yang et al. 2021 (its s0 split): success, execution and planning time (s).
HANDOVERSIM_YANG2021 = {"success": 0.646, "execution": 4.86, "planning": 0.04}

# Table I, the user study (four users): approach time mean and std (s), success rate, per object.
# "Ours" is compared in this harness with mpc-r (the paper's full system selects grasps by reachability).
HOUSEHOLD_OBJECTS = ["box", "newspaper", "plate", "mug", "remote", "toothpaste", "scissors", "towel", "pen", "spoon"]
TABLE_I = {
    "yang2021": {
        "approach": [(7.5, 2.4), (8.8, 1.0), (10.0, 1.2), (14.0, 6.3), (11.5, 6.6), (9.0, 1.2), (10.5, 5.8),
                     (9.5, 3.1), (9.5, 1.3), (10.5, 1.0)],
        "approach_average": (10.1, 3.7),
        "success": [0.667, 1.0, 0.667, 1.0, 0.8, 0.667, 0.667, 0.8, 0.5, 0.8],
        "success_average": 0.757,
    },
    "mpc-r": {
        "approach": [(6.5, 2.5), (6.3, 1.0), (5.8, 2.1), (5.3, 1.3), (8.8, 7.1), (10.8, 6.7), (15.3, 4.9),
                     (4.3, 1.3), (6.5, 3.9), (5.8, 2.1)],
        "approach_average": (7.5, 4.7),
        "success": [0.667, 0.8, 1.0, 0.667, 0.5, 0.667, 0.8, 0.667, 1.0, 0.667],
        "success_average": 0.743,
    },
}
PAPER_NAMES = {"yang2021": "Yang et al.", "mpc-r": "Ours"}
