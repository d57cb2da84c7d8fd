"""Reading the per-episode JSON files of a results tree.

Any folder below the root that holds episodes/SCENARIO/METHOD/seed_N.json is read; each episode is grouped
by its own fields (perception, and the suite named by its scenario's prefix: location_, rotation_,
household_), so the main job's results/ and a tree of several runs (vision/, oracle/) both work.
"""
import json
import pathlib
from dataclasses import dataclass


# The task phases of an episode's tcp_jerk_by_phase, in its order.
PHASES = ("approach", "grasp", "drop")


class ReportError(Exception):
    """Bad input: names the file and the key."""


@dataclass(frozen=True)
class Episode:
    path: str
    suite: str
    scenario: str
    method: str
    perception: str
    seed: int
    success: bool
    failure: str
    approach_s: float  # NaN unless success
    total_s: float
    speed_median: float
    acc_median: float
    jerk_median: float
    human_contacts: int
    version: str
    protocol: str = "paper"  # files from before the protocols existed are the paper's
    execution_s: float = float("nan")  # HandoverSim's times: simulated to success, under its protocol
    planning_s: float = float("nan")   # the robot's wall-clock compute
    # The jerk median per task phase (approach, grasp, drop); NaN for a phase not moved in, or a file from
    # before the phases were recorded.
    phase_jerk_median: tuple = (float("nan"),) * len(PHASES)


def _get(data, path, key, kind):
    node = data
    for part in key.split("/"):
        if not isinstance(node, dict) or part not in node:
            raise ReportError(f"{path}: key '{key}' missing")
        node = node[part]
    if kind is float:
        if node is None:
            return float("nan")
        if isinstance(node, bool) or not isinstance(node, (int, float)):
            raise ReportError(f"{path}: key '{key}' is not a number")
        return float(node)
    if kind is int and (isinstance(node, bool) or not isinstance(node, int)):
        raise ReportError(f"{path}: key '{key}' is not an integer")
    if kind is bool and not isinstance(node, bool):
        raise ReportError(f"{path}: key '{key}' is not true or false")
    if kind is str and not isinstance(node, str):
        raise ReportError(f"{path}: key '{key}' is not a string")
    if kind is list and not isinstance(node, list):
        raise ReportError(f"{path}: key '{key}' is not a list")
    return node


def _phase_jerks(data, path):
    phases = data.get("tcp_jerk_by_phase")
    if phases is None:
        return (float("nan"),) * len(PHASES)
    if not isinstance(phases, dict):
        raise ReportError(f"{path}: key 'tcp_jerk_by_phase' is not an object")
    out = []
    for p in PHASES:
        if phases.get(p) is None:
            out.append(float("nan"))
        else:
            out.append(_get(phases, path, f"{p}/median", float))
    return tuple(out)


def suite_of(scenario):
    return scenario.split("_", 1)[0] if "_" in scenario else scenario


def read_episode(path):
    try:
        data = json.loads(pathlib.Path(path).read_text())
    except (OSError, UnicodeDecodeError) as e:
        raise ReportError(f"{path}: cannot read ({e})") from None
    except json.JSONDecodeError as e:
        raise ReportError(f"{path}: not JSON ({e})") from None
    if not isinstance(data, dict):
        raise ReportError(f"{path}: not a JSON object")
    success = _get(data, path, "success", bool)
    failure = data.get("failure")
    if failure is not None and not isinstance(failure, str):
        raise ReportError(f"{path}: key 'failure' is not a string or null")
    scenario = _get(data, path, "scenario", str)
    approach = _get(data, path, "approach_time_s", float)
    total = _get(data, path, "total_time_s", float)
    return Episode(
        path=str(path), suite=suite_of(scenario), scenario=scenario, method=_get(data, path, "method", str),
        perception=_get(data, path, "perception", str), seed=_get(data, path, "seed", int), success=success,
        failure=failure or "", approach_s=approach if success else float("nan"),
        total_s=total if success else float("nan"), speed_median=_get(data, path, "tcp_speed/median", float),
        acc_median=_get(data, path, "tcp_acc/median", float), jerk_median=_get(data, path, "tcp_jerk/median", float),
        human_contacts=len(_get(data, path, "robot_human_contacts", list)), version=str(data.get("version", "")),
        protocol=_get(data, path, "protocol", str) if "protocol" in data else "paper",
        execution_s=_get(data, path, "execution_time_s", float) if "execution_time_s" in data else float("nan"),
        planning_s=_get(data, path, "planning_time_s", float) if "planning_time_s" in data else float("nan"),
        phase_jerk_median=_phase_jerks(data, path))


def read_tree(root):
    """Every episode below root, sorted by path; ReportError if there are none or one is malformed."""
    root = pathlib.Path(root)
    if not root.is_dir():
        raise ReportError(f"{root}: not a folder")
    paths = sorted(p for p in root.rglob("seed_*.json") if p.parent.parent.parent.name == "episodes")
    if not paths:
        raise ReportError(f"{root}: no episodes (expected */episodes/SCENARIO/METHOD/seed_N.json below it)")
    return [read_episode(p) for p in paths]
