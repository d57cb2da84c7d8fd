"""report.md: every table of the report, the paper's numbers beside ours."""
import collections
import math

import numpy as np

from . import bootstrap, grouping, paper
from .episodes import PHASES


def pct(x):
    return "-" if not math.isfinite(x) else f"{100 * x:.1f}%"


def sec(x):
    return "-" if not math.isfinite(x) else f"{x:.2f}"


def ci(lo_hi, scale=1.0, digits=1):
    lo, hi = lo_hi
    if not (math.isfinite(lo) and math.isfinite(hi)):
        return ""
    return f" [{scale * lo:.{digits}f}, {scale * hi:.{digits}f}]"


def mean_std(values):
    v = [x for x in values if math.isfinite(x)]
    if not v:
        return "-"
    return f"{np.mean(v):.2f} +- {np.std(v, ddof=1) if len(v) > 1 else 0.0:.2f}"


def _episodes(by_scenario):
    return [e for s in sorted(by_scenario) for e in by_scenario[s]]


def _motion_scenarios(by_suite):
    """Per method, its location and rotation episodes by scenario (the motion statistics' sample)."""
    per_method = collections.defaultdict(dict)
    for s in ("location", "rotation"):
        for m, by_scenario in by_suite.get(s, {}).items():
            per_method[m].update(by_scenario)
    return per_method


def _motion_episodes(by_suite):
    """Per method, the motion statistics' episodes in one list."""
    return {m: _episodes(by_scenario) for m, by_scenario in _motion_scenarios(by_suite).items()}


def method_table(suite, by_method):
    lines = ["| method | configurations | success | approach time (s) | total time (s) | jerk median (m/s^3) | human contacts | failures | paper: success, approach, total |",
             "|---|---|---|---|---|---|---|---|---|"]
    for m in grouping.methods_in(by_method):
        groups = grouping.configurations(by_method[m])
        eps = _episodes(by_method[m])
        rate, _, _ = bootstrap.figures(groups)
        rate_ci, app_ci, tot_ci = bootstrap.intervals(groups)
        ok = [e for e in eps if e.success]
        fails = collections.Counter(e.failure for e in eps if not e.success)
        failures = " ".join(f"{k}:{v}" for k, v in sorted(fails.items())) or "-"
        p = paper.LOCATION.get(m) if suite == "location" else None
        paper_cell = f"{pct(p['success'])}, {p['approach']:.1f}, {p['total']:.1f}" if p else ""
        jerk = np.median([e.jerk_median for e in eps]) if eps else math.nan
        lines.append(
            f"| {m} | {len(groups)} | {pct(rate)} ({len(ok)}/{len(eps)}){ci(rate_ci, 100)} | "
            f"{mean_std([e.approach_s for e in ok])}{ci(app_ci, digits=2)} | {mean_std([e.total_s for e in ok])}{ci(tot_ci, digits=2)} | "
            f"{jerk:.3f} | {sum(e.human_contacts > 0 for e in eps)} | {failures} | {paper_cell} |")
    return lines


def comparisons(suite, by_method):
    """Each method minus yang2021, and the pairs of the paper's claims."""
    methods = grouping.methods_in(by_method)
    pairs = [(m, grouping.BASELINE) for m in methods if m != grouping.BASELINE and grouping.BASELINE in methods]
    for s, a, b, _, _ in paper.CLAIMS:
        if s == suite and a in methods and b in methods and (a, b) not in pairs:
            pairs.append((a, b))
    return pairs


def difference_table(suite, by_method):
    pairs = comparisons(suite, by_method)
    if not pairs:
        return []
    claims = {(a, b, f): v for s, a, b, f, v in paper.CLAIMS if s == suite}
    lines = ["| difference | configurations | success (points) | approach time (s) | total time (s) | paper |",
             "|---|---|---|---|---|---|"]
    for a, b in pairs:
        shared = grouping.shared_scenarios(by_method[a], by_method[b])
        point, cis = bootstrap.difference(grouping.configurations(by_method[a], shared),
                                          grouping.configurations(by_method[b], shared))
        said = []
        for f, unit in (("success", "points"), ("approach", "s"), ("total", "s")):
            if (a, b, f) in claims:
                v = claims[(a, b, f)]
                said.append(f"{f} {100 * v:+.1f} {unit}" if f == "success" else f"{f} {v:+.1f} {unit}")
        lines.append(f"| {a} - {b} | {len(shared)} | {100 * point[0]:+.1f}{ci(cis[0], 100)} | {point[1]:+.2f}{ci(cis[1], digits=2)} | "
                     f"{point[2]:+.2f}{ci(cis[2], digits=2)} | {'; '.join(said)} |")
    return lines


def household_tables(by_method):
    """Table I: approach time and success per object, the paper's two rows beside every method's."""
    methods = grouping.methods_in(by_method)
    objects = sorted({s.split("_", 1)[1] for m in methods for s in by_method[m]},
                     key=lambda o: (paper.HOUSEHOLD_OBJECTS.index(o) if o in paper.HOUSEHOLD_OBJECTS else 99, o))
    head = "| object | " + " | ".join(f"paper {paper.PAPER_NAMES[m]} ({m})" for m in paper.TABLE_I) + " | " + " | ".join(methods) + " |"
    rule = "|---" * (1 + len(paper.TABLE_I) + len(methods)) + "|"
    app, suc = [head, rule], [head, rule]
    for o in objects + ["average"]:
        row_a, row_s = [o], [o]
        for m, t in paper.TABLE_I.items():
            if o == "average":
                row_a.append("%.1f +- %.1f" % t["approach_average"])
                row_s.append(pct(t["success_average"]))
            elif o in paper.HOUSEHOLD_OBJECTS:
                i = paper.HOUSEHOLD_OBJECTS.index(o)
                row_a.append("%.1f +- %.1f" % t["approach"][i])
                row_s.append(pct(t["success"][i]))
            else:
                row_a.append("")
                row_s.append("")
        for m in methods:
            if o == "average":
                eps = _episodes(by_method[m])
            else:
                eps = by_method[m].get("household_" + o, [])
            ok = [e for e in eps if e.success]
            row_a.append(mean_std([e.approach_s for e in ok]))
            row_s.append(f"{pct(len(ok) / len(eps)) if eps else '-'} ({len(ok)}/{len(eps)})")
        app.append("| " + " | ".join(row_a) + " |")
        suc.append("| " + " | ".join(row_s) + " |")
    return app, suc


def handoversim_table(by_method):
    """HandoverSim's figures: success, mean execution / planning / total time of the successes, failure shares."""
    p = paper.HANDOVERSIM_YANG2021
    lines = ["| method | success | execution (s) | planning (s) | total (s) | hand contact | object drop | timeout |",
             "|---|---|---|---|---|---|---|---|",
             f"| Yang et al. 2021, HandoverSim s0 (published) | {pct(p['success'])} | {p['execution']:.2f} | {p['planning']:.2f} | "
             f"{p['execution'] + p['planning']:.2f} | | | |"]
    for m in grouping.methods_in(by_method):
        eps = _episodes(by_method[m])
        ok = [e for e in eps if e.success]
        share = lambda f: pct(sum(e.failure == f for e in eps) / len(eps))  # noqa: E731
        ex = np.mean([e.execution_s for e in ok]) if ok else math.nan
        pl = np.mean([e.planning_s for e in ok]) if ok else math.nan
        lines.append(f"| {m} | {pct(len(ok) / len(eps))} ({len(ok)}/{len(eps)}) | {sec(ex)} | "
                     f"{'-' if not math.isfinite(pl) else f'{pl:.3f}'} | {sec(ex + pl)} | {share('hand_contact')} | "
                     f"{share('object_drop')} | {share('timeout')} |")
    return lines


def motion_table(by_suite):
    """Per method, over the location and rotation episodes: quartiles of the per-episode medians."""
    per_method = _motion_episodes(by_suite)
    if not per_method:
        return []
    lines = ["| method | episodes | TCP speed (m/s) | TCP acceleration (m/s^2) | TCP jerk (m/s^3) |", "|---|---|---|---|---|"]

    def q(v):
        a = np.percentile(v, [25, 50, 75])
        return f"{a[1]:.3f} ({a[0]:.3f}-{a[2]:.3f})"

    for m in grouping.methods_in(per_method):
        eps = per_method[m]
        lines.append(f"| {m} | {len(eps)} | {q([e.speed_median for e in eps])} | {q([e.acc_median for e in eps])} | {q([e.jerk_median for e in eps])} |")
    return lines


def phase_jerk_table(by_suite):
    """Per method, over the location and rotation episodes: the per-episode jerk medians of each task phase,
    median (quartiles) and mean +- standard error; empty without phase data (files from before it)."""
    per_method = _motion_episodes(by_suite)
    rows = []
    for m in grouping.methods_in(per_method):
        cells = []
        for i in range(len(PHASES)):
            v = np.array([e.phase_jerk_median[i] for e in per_method[m]])
            v = v[np.isfinite(v)]
            if len(v) == 0:
                cells.append("")
                continue
            a = np.percentile(v, [25, 50, 75])
            se = v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else math.nan
            cells.append(f"{a[1]:.3f} ({a[0]:.3f}-{a[2]:.3f}); {v.mean():.3f} +- {se:.3f} (n {len(v)})")
        if any(cells):
            rows.append(f"| {m} | " + " | ".join(cells) + " |")
    if not rows:
        return []
    return ["| method | " + " | ".join(f"{p} jerk (m/s^3)" for p in PHASES) + " |", "|---" * (len(PHASES) + 1) + "|"] + rows


# The pairs behind the paper's jerk claims: the goal set smoothest, the MPC smoother than the baseline.
JERK_PAIRS = (("mpc-goalset", "mpc"), ("mpc-goalset", "yang2021"), ("mpc", "yang2021"))


def jerk_difference_table(by_suite):
    """Paired differences of the mean per-episode jerk median (whole episode, then each phase) over the
    location and rotation configurations both methods ran."""
    by_method = _motion_scenarios(by_suite)
    values = [("episode", lambda e: e.jerk_median)] + [
        (p, (lambda i: lambda e: e.phase_jerk_median[i])(i)) for i, p in enumerate(PHASES)]
    lines = []
    for a, b in JERK_PAIRS:
        if a not in by_method or b not in by_method:
            continue
        shared = grouping.shared_scenarios(by_method[a], by_method[b])
        ga, gb = grouping.configurations(by_method[a], shared), grouping.configurations(by_method[b], shared)
        cells = []
        for _, value in values:
            point, (lo, hi) = bootstrap.mean_difference(ga, gb, value)
            cells.append("" if not math.isfinite(point) else f"{point:+.3f} [{lo:+.3f}, {hi:+.3f}]")
        lines.append(f"| {a} - {b} | {len(shared)} | " + " | ".join(cells) + " |")
    if not lines:
        return []
    return ["| difference | configurations | " + " | ".join(f"{n} jerk (m/s^3)" for n, _ in values) + " |",
            "|---" * (len(values) + 2) + "|"] + lines
