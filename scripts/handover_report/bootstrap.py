"""95% intervals by a percentile bootstrap over configurations (as benchmarks/harness/bootstrap.h): a
configuration's episodes (one scenario, one method, trials until 3 successes) are not independent draws, the
configurations are. Each resample draws as many configurations as there are, with replacement, and pools
their episodes: success rate = successes / episodes, times = means over the pooled successful episodes.
Seeded; numpy's generator, so the intervals may differ from summary.md's in the last digit."""
import math

import numpy as np

RESAMPLES = 2000


class Pooled:
    """Per configuration: episodes, successes, and the sums of the successful episodes' times."""

    def __init__(self, groups):
        # groups: list (one per configuration) of lists of Episode
        self.episodes = np.array([len(g) for g in groups], dtype=float)
        self.successes = np.array([sum(e.success for e in g) for g in groups], dtype=float)
        # Times of the successes that have them (under HandoverSim's protocol a success may end before the
        # paper's total time is defined).
        def finite(g, attr):
            return [getattr(e, attr) for e in g if e.success and math.isfinite(getattr(e, attr))]
        self.approach_n = np.array([len(finite(g, "approach_s")) for g in groups], dtype=float)
        self.total_n = np.array([len(finite(g, "total_s")) for g in groups], dtype=float)
        self.approach = np.array([sum(finite(g, "approach_s")) for g in groups], dtype=float)
        self.total = np.array([sum(finite(g, "total_s")) for g in groups], dtype=float)

    def figures(self, draw=None):
        """(success rate, approach mean, total mean) of the configurations `draw` (rows of indices) or all."""
        if draw is None:
            draw = np.arange(len(self.episodes))[None, :]
        with np.errstate(invalid="ignore", divide="ignore"):
            rate = self.successes[draw].sum(1) / self.episodes[draw].sum(1)
            approach = self.approach[draw].sum(1) / self.approach_n[draw].sum(1)
            total = self.total[draw].sum(1) / self.total_n[draw].sum(1)
        return rate, approach, total


def _draws(configurations, seed, resamples):
    return np.random.default_rng(seed).integers(0, configurations, size=(resamples, configurations))


def _interval(values):
    v = values[np.isfinite(values)]
    if v.size == 0:
        return (math.nan, math.nan)
    return (float(np.percentile(v, 2.5)), float(np.percentile(v, 97.5)))


def figures(groups):
    rate, approach, total = Pooled(groups).figures()
    return float(rate[0]), float(approach[0]), float(total[0])


def intervals(groups, seed=1, resamples=RESAMPLES):
    """((low, high) for success rate, approach mean, total mean) of one method's configurations."""
    if not groups:
        return [(math.nan, math.nan)] * 3
    draw = _draws(len(groups), seed, resamples)
    return [_interval(v) for v in Pooled(groups).figures(draw)]


def difference(groups_a, groups_b, seed=1, resamples=RESAMPLES):
    """Point estimates and intervals of a - b, paired: groups_a[i] and groups_b[i] are one configuration."""
    if len(groups_a) != len(groups_b):
        raise ValueError("difference: the methods hold different configurations")
    if not groups_a:
        return [math.nan] * 3, [(math.nan, math.nan)] * 3
    a, b = Pooled(groups_a), Pooled(groups_b)
    point = [float(x[0] - y[0]) for x, y in zip(a.figures(), b.figures())]
    draw = _draws(len(groups_a), seed, resamples)
    return point, [_interval(x - y) for x, y in zip(a.figures(draw), b.figures(draw))]


def _mean_of(groups, value):
    """Per configuration: the sum and the count of the finite `value(e)` of its episodes."""
    sums, counts = [], []
    for g in groups:
        v = [x for x in map(value, g) if math.isfinite(x)]
        sums.append(sum(v))
        counts.append(len(v))
    return np.array(sums, dtype=float), np.array(counts, dtype=float)


def mean_difference(groups_a, groups_b, value, seed=1, resamples=RESAMPLES):
    """The pooled mean of value(episode) over a's episodes minus b's, paired by configuration (as
    difference): point estimate and 95% interval; NaN where either has no finite value."""
    if len(groups_a) != len(groups_b):
        raise ValueError("mean_difference: the methods hold different configurations")
    if not groups_a:
        return math.nan, (math.nan, math.nan)
    (sa, na), (sb, nb) = _mean_of(groups_a, value), _mean_of(groups_b, value)
    draw = np.vstack([np.arange(len(groups_a))[None, :], _draws(len(groups_a), seed, resamples)])
    with np.errstate(invalid="ignore", divide="ignore"):
        d = sa[draw].sum(1) / na[draw].sum(1) - sb[draw].sum(1) / nb[draw].sum(1)
    return float(d[0]), _interval(d[1:])
