#!/usr/bin/python3
"""The report of a parameter sweep (`handover sweep`): per grid point and method, success rate and times
with 95% bootstrap intervals; one plot per grid key.

    scripts/sweep_report.py SWEEP_DIR [--out DIR]

Reads SWEEP_DIR/sweep.csv and writes DIR (default SWEEP_DIR/report/): sweep.md (a row per grid point and
method) and sweep_KEY.png per grid key (success rate and approach time against the key's values, one line
per method, the other keys pooled). Intervals: percentile bootstrap over configurations (a configuration:
one grid point's scenario; its seeds are its episodes), as scripts/report.py. Exits 2 on a malformed file.
"""
import argparse
import collections
import csv
import math
import pathlib
import sys
from types import SimpleNamespace

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from handover_report import bootstrap, grouping  # noqa: E402
from handover_report.episodes import ReportError  # noqa: E402
from handover_report.tables import ci, mean_std, pct  # noqa: E402

FIXED = ["point", "config_fingerprint"]
AFTER = ["scenario", "method", "seed", "success", "failure", "approach_time_s", "total_time_s"]


def read_sweep(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        raise ReportError(f"{path}: cannot read ({e})") from None
    if not rows:
        raise ReportError(f"{path}: empty")
    head = rows[0]
    if head[:2] != FIXED or "scenario" not in head:
        raise ReportError(f"{path}: header: expected point,config_fingerprint,GRID KEYS...,scenario,... (a sweep.csv)")
    keys = head[2:head.index("scenario")]
    col = {name: i for i, name in enumerate(head)}
    for name in AFTER:
        if name not in col:
            raise ReportError(f"{path}: header: column '{name}' missing")
    episodes = []
    for n, r in enumerate(rows[1:], start=2):
        if len(r) != len(head):
            raise ReportError(f"{path}: line {n}: {len(r)} fields, the header has {len(head)}")
        try:
            success = {"1": True, "0": False}[r[col["success"]]]
            # An empty time: a failure, or a HandoverSim success that ended before the paper's total time.
            approach = float(r[col["approach_time_s"]]) if success and r[col["approach_time_s"]] else math.nan
            total = float(r[col["total_time_s"]]) if success and r[col["total_time_s"]] else math.nan
            point = int(r[col["point"]])
        except (KeyError, ValueError):
            raise ReportError(f"{path}: line {n}: success must be 0 or 1, point an integer, times numbers") from None
        episodes.append(SimpleNamespace(point=point, values=tuple(r[2:2 + len(keys)]), scenario=r[col["scenario"]],
                                        method=r[col["method"]], success=success, approach_s=approach, total_s=total))
    if not episodes:
        raise ReportError(f"{path}: no rows")
    return keys, episodes


def configurations(episodes):
    by = collections.defaultdict(list)
    for e in episodes:
        by[(e.point, e.scenario)].append(e)
    return [by[k] for k in sorted(by)]


def in_order(values):
    """The values of a key, numerically where they are numbers."""
    try:
        return sorted(set(values), key=float)
    except ValueError:
        return sorted(set(values))


def table(keys, episodes):
    lines = ["| point | " + " | ".join(keys) + " | method | success | approach time (s) | total time (s) |",
             "|---" * (len(keys) + 5) + "|"]
    by = collections.defaultdict(list)
    for e in episodes:
        by[(e.point, e.method)].append(e)
    methods = grouping.methods_in({e.method for e in episodes})
    for point in sorted({e.point for e in episodes}):
        for m in methods:
            eps = by.get((point, m))
            if not eps:
                continue
            groups = configurations(eps)
            rate, _, _ = bootstrap.figures(groups)
            cis = bootstrap.intervals(groups)
            ok = [e for e in eps if e.success]
            lines.append(f"| {point} | " + " | ".join(eps[0].values) + f" | {m} | {pct(rate)} ({len(ok)}/{len(eps)}){ci(cis[0], 100)} | "
                         f"{mean_std([e.approach_s for e in ok])}{ci(cis[1], digits=2)} | {mean_std([e.total_s for e in ok])}{ci(cis[2], digits=2)} |")
    return lines


def plot(keys, k, episodes, path):
    values = in_order(e.values[k] for e in episodes)
    methods = grouping.methods_in({e.method for e in episodes})
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
    x = list(range(len(values)))
    for j, m in enumerate(methods):
        stats = []
        for v in values:
            groups = configurations([e for e in episodes if e.method == m and e.values[k] == v])
            fig_ = bootstrap.figures(groups) if groups else (math.nan,) * 3
            cis = bootstrap.intervals(groups) if groups else [(math.nan, math.nan)] * 3
            stats.append((fig_, cis))
        offset = (j - (len(methods) - 1) / 2) * 0.05
        for ax, i, scale in ((axes[0], 0, 100), (axes[1], 1, 1)):
            ys = [scale * s[0][i] for s in stats]
            # Never negative: a pooled estimate can fall outside its resamples' percentiles.
            lo = [max(0.0, y - scale * s[1][i][0]) if math.isfinite(s[1][i][0]) and math.isfinite(y) else 0 for y, s in zip(ys, stats)]
            hi = [max(0.0, scale * s[1][i][1] - y) if math.isfinite(s[1][i][1]) and math.isfinite(y) else 0 for y, s in zip(ys, stats)]
            ax.errorbar([xi + offset for xi in x], ys, yerr=[lo, hi], marker="o", capsize=3, label=m)
    for ax, title in zip(axes, ("success rate (%)", "approach time (s)")):
        ax.set_xticks(x, values)
        ax.set_xlabel(keys[k])
        ax.set_title(title, fontsize=10)
    axes[0].set_ylim(0, 105)
    axes[0].legend(fontsize=8)
    others = [key for i, key in enumerate(keys) if i != k]
    fig.suptitle(f"{keys[k]}" + (f" (pooled over {', '.join(others)})" if others else "") + "; 95% bootstrap intervals", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("sweep", help="the sweep's --out folder (holding sweep.csv)")
    parser.add_argument("--out", help="report folder (default SWEEP/report)")
    args = parser.parse_args()
    root = pathlib.Path(args.sweep)
    out = pathlib.Path(args.out) if args.out else root / "report"
    try:
        keys, episodes = read_sweep(root / "sweep.csv")
    except ReportError as e:
        print(f"sweep_report.py: {e}", file=sys.stderr)
        return 2
    out.mkdir(parents=True, exist_ok=True)
    names = []
    for k, key in enumerate(keys):
        name = "sweep_" + "".join(c if c.isalnum() or c in "._-" else "_" for c in key) + ".png"
        plot(keys, k, episodes, out / name)
        names.append(name)
    md = [f"# Sweep {root}", "", f"{len(episodes)} episodes over {len({e.point for e in episodes})} grid points. "
          "Intervals: 95%, bootstrap over configurations (a grid point's scenario), 2000 resamples, seed 1.", ""]
    md += table(keys, episodes) + [""] + [f"![{n}]({n})" for n in names]
    tmp = out / "sweep.md.tmp"
    tmp.write_text("\n".join(md) + "\n")
    tmp.replace(out / "sweep.md")
    print(f"sweep_report.py: {out}/ sweep.md, " + ", ".join(names))
    return 0


if __name__ == "__main__":
    sys.exit(main())
