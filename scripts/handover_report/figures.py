"""The report's figures (matplotlib, headless): the systematic evaluation, the motion statistics, the
household objects."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import bootstrap, grouping, paper  # noqa: E402

COLORS = {"mpc": "#1f77b4", "mpc-r": "#2ca02c", "mpc-goalset": "#9467bd", "yang2021": "#d62728",
          "yang2021-r": "#ff7f0e", "attractor": "#8c564b", "attractor-r": "#e377c2"}


def _color(m):
    return COLORS.get(m, "#7f7f7f")


def _errors(values, cis):
    """Whisker lengths; none where there is no interval (a bar without successes), and never negative: a
    pooled estimate can fall outside the percentiles of its resamples when few configurations hold it."""
    lo = [max(0.0, v - c[0]) if math.isfinite(c[0]) else 0 for v, c in zip(values, cis)]
    hi = [max(0.0, c[1] - v) if math.isfinite(c[1]) else 0 for v, c in zip(values, cis)]
    return [lo, hi]


def systematic(by_suite, label, path):
    """Success rate, approach and total time per method, one row per suite (location, rotation), with the
    bootstrap's 95% intervals; the paper's stated numbers as black diamonds."""
    suites = [s for s in ("location", "rotation") if s in by_suite] or grouping.suites_in(by_suite)[:1]
    fig, axes = plt.subplots(len(suites), 3, figsize=(12, 3.4 * len(suites)), squeeze=False)
    for row, suite in zip(axes, suites):
        by_method = by_suite[suite]
        methods = grouping.methods_in(by_method)
        figs = [bootstrap.figures(grouping.configurations(by_method[m])) for m in methods]
        cis = [bootstrap.intervals(grouping.configurations(by_method[m])) for m in methods]
        for k, (ax, title, scale) in enumerate(zip(row, ("success rate (%)", "approach time (s)", "total time (s)"), (100, 1, 1))):
            values = [scale * f[k] if math.isfinite(f[k]) else 0 for f in figs]
            errs = _errors(values, [(scale * c[k][0], scale * c[k][1]) for c in cis])
            x = np.arange(len(methods))
            ax.bar(x, values, color=[_color(m) for m in methods], yerr=errs, capsize=3)
            key = ("success", "approach", "total")[k]
            if suite == "location":
                for i, m in enumerate(methods):
                    if m in paper.LOCATION:
                        ax.plot(i, scale * paper.LOCATION[m][key], "kD", ms=6, label="paper" if i == methods.index(m) else None)
            ax.set_xticks(x, methods, rotation=30, ha="right", fontsize=8)
            ax.set_title(f"{suite}: {title}", fontsize=10)
            if k == 0:
                ax.set_ylim(0, 105)
        if suite == "location" and any(m in paper.LOCATION for m in methods):
            row[0].legend(["paper (text)"], loc="lower left", fontsize=8)
    fig.suptitle(f"Systematic evaluation ({label}); bars: 95% bootstrap intervals over configurations", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def motion(by_suite, label, path):
    """Distributions over episodes (location and rotation) of the per-episode median TCP speed,
    acceleration and jerk while the robot works."""
    per_method = {}
    for s in ("location", "rotation"):
        for m, by_scenario in by_suite.get(s, {}).items():
            per_method.setdefault(m, []).extend(e for sc in sorted(by_scenario) for e in by_scenario[sc])
    if not per_method:
        return False
    methods = grouping.methods_in(per_method)
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for ax, (attr, title) in zip(axes, (("speed_median", "TCP speed (m/s)"), ("acc_median", "TCP acceleration (m/s^2)"),
                                        ("jerk_median", "TCP jerk (m/s^3)"))):
        data = [[getattr(e, attr) for e in per_method[m] if math.isfinite(getattr(e, attr))] for m in methods]
        box = ax.boxplot(data, patch_artist=True, showfliers=False)
        for patch, m in zip(box["boxes"], methods):
            patch.set_facecolor(_color(m))
            patch.set_alpha(0.7)
        ax.set_xticks(np.arange(1, len(methods) + 1), methods, rotation=30, ha="right", fontsize=8)
        ax.set_title(f"per-episode median {title}", fontsize=10)
    fig.suptitle(f"Motion statistics ({label}; location and rotation episodes)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def household(by_method, label, path):
    """Approach time (mean of the successful episodes) per object and method; the paper's Table I rows as markers."""
    methods = grouping.methods_in(by_method)
    objects = [o for o in paper.HOUSEHOLD_OBJECTS if any("household_" + o in by_method[m] for m in methods)]
    if not objects:
        return False
    fig, axes = plt.subplots(2, 1, figsize=(12, 6.4), sharex=True)
    width = 0.8 / max(1, len(methods))
    x = np.arange(len(objects))
    for j, m in enumerate(methods):
        app, suc = [], []
        for o in objects:
            eps = by_method[m].get("household_" + o, [])
            ok = [e.approach_s for e in eps if e.success]
            app.append(np.mean(ok) if ok else 0)
            suc.append(100 * len(ok) / len(eps) if eps else 0)
        axes[0].bar(x + (j - (len(methods) - 1) / 2) * width, app, width, color=_color(m), label=m)
        axes[1].bar(x + (j - (len(methods) - 1) / 2) * width, suc, width, color=_color(m))
    for m, marker in (("yang2021", "kv"), ("mpc-r", "k^")):
        t = paper.TABLE_I[m]
        idx = [paper.HOUSEHOLD_OBJECTS.index(o) for o in objects]
        axes[0].plot(x, [t["approach"][i][0] for i in idx], marker, ms=6, label=f"paper {paper.PAPER_NAMES[m]} ({m})")
        axes[1].plot(x, [100 * t["success"][i] for i in idx], marker, ms=6)
    axes[0].set_ylim(0, 1.4 * max(1.0, axes[0].get_ylim()[1]))  # room for the legend
    axes[0].set_ylabel("approach time (s)")
    axes[1].set_ylabel("success rate (%)")
    axes[1].set_ylim(0, 105)
    axes[1].set_xticks(x, objects)
    axes[0].legend(fontsize=7, ncol=5, loc="upper left")
    fig.suptitle(f"Household objects, Table I ({label})", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True
