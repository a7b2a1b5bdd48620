#!/usr/bin/python3
"""Compares two eval results files run for run: prints one line per run whose outcome or
metrics differ (success, steps, final distance, collisions, path length, SPL, fallback and
lost fractions), and per run present in only one file. Prints nothing when they agree;
exits 1 when they do not. Wall times are not compared.

Usage: compare_results.py BEFORE/results.jsonl AFTER/results.jsonl
"""
import json
import sys

KEY = ("episode", "controller", "goal_source", "difficulty", "goals", "max_steps")
FIELDS = ("outcome", "success", "steps", "final_geodesic_m", "collisions", "path_length_m", "spl",
          "fallback_fraction", "lost_fraction", "start_geodesic_m")


def runs(path):
    out = {}
    with open(path) as f:
        for line in f:
            r = json.loads(line)
            out[tuple(r[k] for k in KEY)] = {k: r.get(k) for k in FIELDS}
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    before, after = runs(sys.argv[1]), runs(sys.argv[2])
    differ = False
    for key in sorted(set(before) | set(after)):
        a, b = before.get(key), after.get(key)
        if a is None or b is None:
            print(f"{'|'.join(map(str, key))}: only in {'after' if a is None else 'before'}")
            differ = True
        elif a != b:
            changes = ", ".join(f"{k} {a[k]} -> {b[k]}" for k in FIELDS if a[k] != b[k])
            print(f"{'|'.join(map(str, key))}: {changes}")
            differ = True
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
