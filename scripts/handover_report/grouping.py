"""Episodes grouped as the figures need them: perception -> suite -> method -> scenario -> episodes."""
import collections

METHOD_ORDER = ["mpc", "mpc-r", "mpc-goalset", "yang2021", "yang2021-r", "attractor", "attractor-r"]
SUITE_ORDER = ["location", "rotation", "household"]
BASELINE = "yang2021"


def _ordered(names, order):
    return [n for n in order if n in names] + sorted(n for n in names if n not in order)


def methods_in(by_method):
    return _ordered(set(by_method), METHOD_ORDER)


def suites_in(by_suite):
    return _ordered(set(by_suite), SUITE_ORDER)


def group(episodes):
    """(protocol, perception) -> suite -> method -> scenario -> episodes."""
    tree = collections.defaultdict(lambda: collections.defaultdict(
        lambda: collections.defaultdict(lambda: collections.defaultdict(list))))
    for e in episodes:
        tree[(e.protocol, e.perception)][e.suite][e.method][e.scenario].append(e)
    return tree


def configurations(by_scenario, scenarios=None):
    """The episode lists of `scenarios` (default: all, sorted)."""
    names = sorted(by_scenario) if scenarios is None else scenarios
    return [by_scenario[s] for s in names]


def shared_scenarios(by_scenario_a, by_scenario_b):
    return sorted(set(by_scenario_a) & set(by_scenario_b))
