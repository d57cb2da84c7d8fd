#!/usr/bin/env python3
"""Compares two result folders episode by episode, ignoring what depends on the machine's speed.

    scripts/compare_episodes.py RESULTS_A RESULTS_B [--ignore KEY ...]

Every episodes/SCENARIO/METHOD/seed_N.json in either folder must exist in both and be equal, bit for bit
in every number, once the wall-clock fields (compute, wall_time_s, sim_seconds_per_wall_second) are
removed (and any --ignore KEY, e.g. a key one of them does not have yet). Prints the differences and
exits 1 if there are any; used to check that a refactoring changed no behaviour.
"""
import json
import pathlib
import sys

TIMING = ("compute", "wall_time_s", "sim_seconds_per_wall_second")


def episodes(root):
    base = pathlib.Path(root) / "episodes"
    return {p.relative_to(base): p for p in base.rglob("seed_*.json")}


def load(path, ignore):
    data = json.loads(path.read_text())
    for key in TIMING + tuple(ignore):
        data.pop(key, None)
    return data


def main():
    args = sys.argv[1:]
    ignore = [args[i + 1] for i in range(len(args) - 1) if args[i] == "--ignore"]
    folders = [a for i, a in enumerate(args) if a != "--ignore" and (i == 0 or args[i - 1] != "--ignore")]
    if len(folders) != 2:
        sys.exit(__doc__)
    a, b = episodes(folders[0]), episodes(folders[1])
    differences = 0
    for name in sorted(set(a) | set(b)):
        if name not in a or name not in b:
            print(f"{name}: only in {folders[0] if name in a else folders[1]}")
            differences += 1
            continue
        ja, jb = load(a[name], ignore), load(b[name], ignore)
        if ja != jb:
            keys = sorted(k for k in set(ja) | set(jb) if ja.get(k) != jb.get(k))
            print(f"{name}: differs in {', '.join(keys)}")
            differences += 1
    print(f"{len(set(a) | set(b))} episodes compared, {differences} differ")
    sys.exit(1 if differences else 0)


if __name__ == "__main__":
    main()
