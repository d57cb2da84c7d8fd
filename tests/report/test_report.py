#!/usr/bin/env python3
"""scripts/report.py on a fixture of episode files with known numbers."""
import json
import math
import pathlib
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = pathlib.Path(__file__).resolve().parents[2] / "scripts"
sys.path.insert(0, str(SCRIPTS))
from handover_report import bootstrap  # noqa: E402
from handover_report.episodes import Episode  # noqa: E402


def episode(scenario, method, seed, success, approach=None, perception="oracle", jerk=0.5):
    return {
        "scenario": scenario, "method": method, "seed": seed, "perception": perception, "success": success,
        "failure": None if success else "timeout", "approach_time_s": approach if success else -1.0,
        "total_time_s": approach + 1.5 if success else -1.0, "tcp_speed": {"median": 0.1}, "tcp_acc": {"median": 0.2},
        "tcp_jerk": {"median": jerk}, "robot_human_contacts": [], "version": "fixture",
    }


def write(root, data):
    path = pathlib.Path(root) / "episodes" / data["scenario"] / data["method"] / f"seed_{data['seed']}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data))
    return path


def fixture(root):
    """location: mpc succeeds 5 of 6 (approach 4 s), yang2021 3 of 6 (approach 6 s); household: one object."""
    loc = pathlib.Path(root) / "location"
    for i, scenario in enumerate(["location_banana_left_end", "location_banana_right_end"]):
        for seed in (1, 2, 3):
            write(loc, episode(scenario, "mpc", seed, not (i == 1 and seed == 3), 4.0))
            write(loc, episode(scenario, "yang2021", seed, i == 0, 6.0, jerk=1.0))
    house = pathlib.Path(root) / "household"
    for seed in (1, 2):
        write(house, episode("household_mug", "mpc-r", seed, seed == 1, 3.0))
        write(house, episode("household_mug", "yang2021", seed, True, 5.0 + seed))


def run_report(root, out):
    return subprocess.run([sys.executable, str(SCRIPTS / "report.py"), str(root), "--out", str(out)],
                          capture_output=True, text=True)


def ep(success, approach=float("nan")):
    return Episode(path="", suite="location", scenario="s", method="m", perception="oracle", seed=1, success=success,
                   failure="", approach_s=approach, total_s=approach, speed_median=0, acc_median=0, jerk_median=0,
                   human_contacts=0, version="")


class Bootstrap(unittest.TestCase):
    def test_two_configurations_one_all_success_one_none_span_zero_to_one(self):
        groups = [[ep(True, 1.0)] * 3, [ep(False)] * 3]
        (lo, hi), _, _ = bootstrap.intervals(groups)
        self.assertEqual((lo, hi), (0.0, 1.0))
        self.assertEqual(bootstrap.figures(groups)[0], 0.5)

    def test_a_method_against_itself_differs_by_exactly_zero(self):
        groups = [[ep(True, 2.0), ep(False)], [ep(True, 3.0)]]
        point, cis = bootstrap.difference(groups, groups)
        self.assertEqual(point, [0.0, 0.0, 0.0])
        self.assertEqual(cis, [(0.0, 0.0)] * 3)

    def test_identical_configurations_give_a_point_interval(self):
        groups = [[ep(True, 2.0), ep(False)]] * 4
        rate, approach, _ = bootstrap.intervals(groups)
        self.assertEqual(rate, (0.5, 0.5))
        self.assertEqual(approach, (2.0, 2.0))

    def test_a_success_without_a_total_time_leaves_the_total_mean_to_the_others(self):
        # Under HandoverSim's protocol a success can end before the paper's total time is defined.
        groups = [[ep(True, 2.0)], [Episode(path="", suite="location", scenario="s", method="m", perception="oracle", seed=1,
                                            success=True, failure="", approach_s=4.0, total_s=float("nan"), speed_median=0,
                                            acc_median=0, jerk_median=0, human_contacts=0, version="")]]
        rate, approach, total = bootstrap.figures(groups)
        self.assertEqual((rate, approach, total), (1.0, 3.0, 2.0))

    def test_whiskers_are_never_negative(self):
        from handover_report import figures
        lo, hi = figures._errors([0.5, 1.0], [(0.6, 0.9), (float("nan"), float("nan"))])
        self.assertEqual(lo, [0.0, 0])
        self.assertAlmostEqual(hi[0], 0.4)
        self.assertEqual(hi[1], 0)

    def test_seeded(self):
        groups = [[ep(True, 1.0 + i), ep(i % 2 == 0, 2.0)] for i in range(7)]
        self.assertEqual(bootstrap.intervals(groups, seed=3), bootstrap.intervals(groups, seed=3))
        self.assertTrue(all(math.isfinite(x) for pair in bootstrap.intervals(groups) for x in pair))


class Report(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.root = pathlib.Path(self.tmp.name) / "results"
        self.out = pathlib.Path(self.tmp.name) / "report"
        fixture(self.root)

    def tearDown(self):
        self.tmp.cleanup()

    def test_writes_the_figures_and_the_fixtures_numbers(self):
        r = run_report(self.root, self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        for name in ("systematic_evaluation_oracle.png", "motion_statistics_oracle.png", "household_oracle.png"):
            data = (self.out / name).read_bytes()
            self.assertTrue(data.startswith(b"\x89PNG"), name)
            self.assertGreater(len(data), 10000, name)
        md = (self.out / "report.md").read_text()
        self.assertIn("| mpc | 2 | 83.3% (5/6)", md)
        self.assertIn("| yang2021 | 2 | 50.0% (3/6)", md)
        self.assertIn("4.00 +- 0.00 [4.00, 4.00]", md)  # every success approached in 4 s
        self.assertIn("88.3%, 7.1, 7.9", md)  # the paper's location row for mpc
        # mpc - yang2021: +33.3 points, -2 s; the paper's claimed difference beside it.
        self.assertRegex(md, r"\| mpc - yang2021 \| 2 \| \+33\.3 \[[-0-9.]+, [-0-9.]+\] \| -2\.00 \[-2\.00, -2\.00\]")
        self.assertIn("approach -4.4 s", md)
        # Table I: the mug, paper rows and ours.
        self.assertRegex(md, r"\| mug \| 14\.0 \+- 6\.3 \| 5\.3 \+- 1\.3 \| 3\.00 \+- 0\.00 \| 6\.50 \+- 0\.71 \|")
        self.assertRegex(md, r"\| mug \| 100\.0% \| 66\.7% \| 50\.0% \(1/2\) \| 100\.0% \(2/2\) \|")

    def test_handoversim_episodes_get_their_own_section_and_table(self):
        hs = self.root / "handoversim"
        for seed, success in ((1, True), (2, True), (3, False)):
            data = episode("location_banana_left_end", "mpc", seed, success, 4.0)
            data.update(protocol="handoversim", execution_time_s=6.0 + seed if success else None, planning_time_s=0.25)
            write(hs, data)
        r = run_report(self.root, self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        md = (self.out / "report.md").read_text()
        self.assertIn("## oracle perception, paper protocol", md)
        self.assertIn("## oracle perception, handoversim protocol", md)
        self.assertIn("| Yang et al. 2021, HandoverSim s0 (published) | 64.6% | 4.86 | 0.04 |", md)
        self.assertIn("| mpc | 66.7% (2/3) | 7.50 | 0.250 | 7.75 | 0.0% | 0.0% | 33.3% |", md)
        self.assertTrue((self.out / "systematic_evaluation_oracle_handoversim.png").exists())
        self.assertIn("| mpc | 2 | 83.3% (5/6)", md, "the paper-protocol episodes are counted apart")

    def test_the_jerk_by_phase_table_reads_each_phase_and_skips_files_without_it(self):
        # mpc's six fixture episodes have no phases (files from before them); three more have approach jerk
        # medians 1, 2, 3 and a grasp phase of 0.5, no drop.
        for seed, jerk in ((11, 1.0), (12, 2.0), (13, 3.0)):
            data = episode("location_banana_left_end", "mpc", seed, True, 4.0)
            data["tcp_jerk_by_phase"] = {"approach": {"median": jerk, "samples": 300}, "grasp": {"median": 0.5, "samples": 80},
                                         "drop": None}
            write(self.root / "location", data)
        r = run_report(self.root, self.out)
        self.assertEqual(r.returncode, 0, r.stderr)
        md = (self.out / "report.md").read_text()
        self.assertIn("### TCP jerk by task phase", md)
        # Median 2 (quartiles 1.5-2.5), mean 2 +- 1/sqrt(3); grasp 0.5 +- 0; no drop cell; yang2021 has no row.
        self.assertIn("| mpc | 2.000 (1.500-2.500); 2.000 +- 0.577 (n 3) | 0.500 (0.500-0.500); 0.500 +- 0.000 (n 3) |  |", md)
        self.assertNotRegex(md, r"\| yang2021 \| [0-9.]+ \([0-9.-]+\); ")
        # Whole-episode jerk: mpc 0.5 in every episode, yang2021 1.0: -0.5 exactly; no approach pair (yang2021
        # has no phases).
        self.assertIn("| mpc - yang2021 | 2 | -0.500 [-0.500, -0.500] |  |", md)
        bad = episode("location_banana_left_end", "mpc", 14, True, 4.0)
        bad["tcp_jerk_by_phase"] = {"approach": {"mean": 1.0}}
        path = write(self.root / "location", bad)
        r = run_report(self.root, self.out)
        self.assertEqual(r.returncode, 2)
        self.assertIn(str(path), r.stderr)
        self.assertIn("approach/median", r.stderr)

    def test_a_malformed_episode_exits_2_naming_the_file_and_the_key(self):
        bad = episode("location_banana_left_end", "mpc", 9, True, 4.0)
        del bad["tcp_jerk"]
        path = write(self.root / "location", bad)
        r = run_report(self.root, self.out)
        self.assertEqual(r.returncode, 2)
        self.assertIn(str(path), r.stderr)
        self.assertIn("tcp_jerk/median", r.stderr)
        self.assertFalse((self.out / "report.md").exists())

    def test_a_folder_without_episodes_exits_2(self):
        empty = pathlib.Path(self.tmp.name) / "empty"
        empty.mkdir()
        r = run_report(empty, self.out)
        self.assertEqual(r.returncode, 2)
        self.assertIn("no episodes", r.stderr)


SWEEP_HEAD = ("point,config_fingerprint,mppi.particles,scenario,method,seed,success,failure,approach_time_s,total_time_s,"
              "grasp_attempts,tcp_speed_median,tcp_acc_median,tcp_jerk_median,min_hand_distance_m,occluded_fraction,"
              "human_contacts,sim_time_s\n")


class SweepReport(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = pathlib.Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def run_it(self):
        return subprocess.run([sys.executable, str(SCRIPTS / "sweep_report.py"), str(self.dir)], capture_output=True, text=True)

    def test_a_row_per_point_and_method_and_a_plot_per_key(self):
        rows = [SWEEP_HEAD]
        for point, particles, ok in ((0, 200, (1, 1, 0, 0)), (1, 500, (1, 1, 1, 1))):
            for i, success in enumerate(ok):
                scenario, seed = ("location_a", "location_b")[i // 2], 1 + i % 2
                times = f"{3 + point},{5 + point}" if success else ","
                rows.append(f"{point},ff{point},{particles},{scenario},mpc,{seed},{success},{'' if success else 'timeout'},{times},1,0.1,0.2,0.5,0.05,0,0,9\n")
        (self.dir / "sweep.csv").write_text("".join(rows))
        r = self.run_it()
        self.assertEqual(r.returncode, 0, r.stderr)
        md = (self.dir / "report" / "sweep.md").read_text()
        self.assertIn("| 0 | 200 | mpc | 50.0% (2/4) [0.0, 100.0] | 3.00 +- 0.00 [3.00, 3.00] |", md)
        self.assertIn("| 1 | 500 | mpc | 100.0% (4/4) [100.0, 100.0] | 4.00 +- 0.00 [4.00, 4.00] |", md)
        self.assertTrue((self.dir / "report" / "sweep_mppi.particles.png").read_bytes().startswith(b"\x89PNG"))

    def test_a_malformed_sweep_csv_exits_2_naming_the_line(self):
        (self.dir / "sweep.csv").write_text(SWEEP_HEAD + "0,ff,200,location_a,mpc,1,yes,,3,5,1,0.1,0.2,0.5,0.05,0,0,9\n")
        r = self.run_it()
        self.assertEqual(r.returncode, 2)
        self.assertIn("sweep.csv: line 2", r.stderr)


if __name__ == "__main__":
    unittest.main()
