#!/usr/bin/python3
"""The report of a results folder: the paper's figures and tables from the per-episode JSON files.

    scripts/report.py RESULTS_DIR [--out DIR]

Reads every */episodes/SCENARIO/METHOD/seed_N.json below RESULTS_DIR (the main job's results/, or a tree of
several runs: each episode is grouped by its perception and its scenario's suite) and writes DIR (default
RESULTS_DIR/report/): report.md (per suite and perception: every method's success rate and times with 95%
bootstrap intervals over configurations, the paper's numbers beside; each method minus yang2021 and the
paper's claimed differences, paired; Table I; motion statistics; under HandoverSim's protocol its own
figures beside its published row), systematic_evaluation_P.png, motion_statistics_P.png and household_P.png
for each perception P (P_handoversim for episodes run with --protocol handoversim). Exits 2 naming the file and the key on
a malformed episode. Needs Debian's python3-matplotlib (scripts/setup.sh installs it).
"""
import argparse
import os
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from handover_report import figures, grouping, tables  # noqa: E402
from handover_report.episodes import ReportError, read_tree  # noqa: E402


def write_atomic(path, text):
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def report(root, out):
    episodes = read_tree(root)
    out.mkdir(parents=True, exist_ok=True)
    tree = grouping.group(episodes)
    versions = sorted({e.version for e in episodes if e.version})
    md = [f"# Report of {root}", "",
          f"{len(episodes)} episodes; program {', '.join(versions) or 'unknown'}. Written by `scripts/report.py {root}`.",
          "Intervals: 95%, percentile bootstrap over configurations (2000 resamples, seed 1); differences paired "
          "(each resample draws the same configurations for both methods). An interval holding 0 does not tell "
          "the two apart. Paper: the numbers its text and Table I state (its figures' bars are not read off).", ""]
    written = []
    for protocol, perception in sorted(tree, key=lambda k: (k[0] != "paper", k)):
        by_suite = tree[(protocol, perception)]
        tag = perception if protocol == "paper" else f"{perception}_{protocol}"
        label = f"{perception} perception" + ("" if protocol == "paper" else f", {protocol} protocol")
        md += [f"## {perception} perception, {protocol} protocol", ""]
        if protocol == "handoversim":
            md += ["HandoverSim's rules (`--protocol handoversim`): success once the released object is held by both "
                   "fingers near the goal (defaults: within 0.15 m for 0.1 s; `episode.handoversim` of the run "
                   "configuration may change them, and summary.md states the values used); hand contact, object drop, "
                   "timeout (default 13 s from the episode's start). Execution: simulated time to success; planning: "
                   "the robot's wall-clock compute.", ""]
        for suite in grouping.suites_in(by_suite):
            md += [f"### {suite}", ""] + tables.method_table(suite, by_suite[suite]) + [""]
            if protocol == "handoversim":
                md += [f"HandoverSim's figures ({suite}):", ""] + tables.handoversim_table(by_suite[suite]) + [""]
            diff = tables.difference_table(suite, by_suite[suite])
            if diff:
                md += diff + [""]
            if suite == "rotation":
                md += ["The paper states, without numbers: " + "; ".join(tables.paper.ROTATION_CLAIMS) + ".", ""]
        if "household" in by_suite:
            app, suc = tables.household_tables(by_suite["household"])
            md += ["### Table I: household objects, approach time (s, mean +- std of the successful episodes)", ""] + app + [""]
            md += ["### Table I: household objects, success rate", ""] + suc + [""]
            name = f"household_{tag}.png"
            if figures.household(by_suite["household"], label, out / name):
                written.append(name)
                md += [f"![household]({name})", ""]
        motion = tables.motion_table(by_suite)
        if motion:
            md += ["### Motion statistics (location and rotation episodes): median (quartiles) of the per-episode medians", ""]
            md += motion + ["", "The paper states, without numbers: " + "; ".join(tables.paper.MOTION_CLAIMS) + ".", ""]
            phases = tables.phase_jerk_table(by_suite)
            if phases:
                md += ["### TCP jerk by task phase (location and rotation episodes): median (quartiles) and mean +- "
                       "standard error of the per-episode medians; approach: Wait and Approach once the robot moved, "
                       "where the methods' own motion runs; grasp: the straight lines in and out; drop: to the place "
                       "pose and home", ""] + phases + [""]
                md += ["Paired differences of the mean per-episode jerk median (95% bootstrap over the configurations "
                       "both ran):", ""] + tables.jerk_difference_table(by_suite) + [""]
            name = f"motion_statistics_{tag}.png"
            if figures.motion(by_suite, label, out / name):
                written.append(name)
                md += [f"![motion statistics]({name})", ""]
        name = f"systematic_evaluation_{tag}.png"
        figures.systematic(by_suite, label, out / name)
        written.append(name)
        md += [f"![systematic evaluation]({name})", ""]
    write_atomic(out / "report.md", "\n".join(md))
    return ["report.md"] + written


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", help="results folder (the main job's results/)")
    parser.add_argument("--out", help="report folder (default RESULTS/report)")
    args = parser.parse_args()
    root = pathlib.Path(args.results)
    out = pathlib.Path(args.out) if args.out else root / "report"
    try:
        files = report(root, out)
    except ReportError as e:
        print(f"report.py: {e}", file=sys.stderr)
        return 2
    print(f"report.py: {out}/ " + ", ".join(files))
    return 0


if __name__ == "__main__":
    sys.exit(main())
