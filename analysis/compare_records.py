#!/usr/bin/python3
"""Compares two run-record files (JSON Lines, docs/run_records.md) run by run and field by field,
apart from the fields that measure time or memory and the code version: the check that a change
left the outcomes of a sweep as they were. Runs are matched by (planner, objects, seed,
failures). States expanded and generated of a run that ended at the time limit in both files are
counted apart: how far a search gets before the clock stops depends on the machine's load.

Usage: analysis/compare_records.py [--ignore FIELD]... BEFORE.jsonl AFTER.jsonl
  (exit 0: no difference). --ignore leaves one more field out, e.g. `host` when the two files
  come from different machines.
"""
import json
import sys

IGNORED = {"peak_memory_mb", "code_version"}  # and every field ending in _s (a time)
COUNTS = {"states_expanded", "states_generated"}


def load(path):
    with open(path, encoding="utf-8") as f:
        records = [json.loads(line) for line in f if line.strip()]
    return {(r["planner"], r["objects"], r["seed"], r["failures"]): r for r in records}


def main(before_path, after_path, ignored):
    before, after = load(before_path), load(after_path)
    differences = compared = limited_counts = 0
    for key in sorted(set(before) ^ set(after)):
        print("only in", before_path if key in before else after_path, key)
        differences += 1
    both = sorted(set(before) & set(after))
    limited = [k for k in both if before[k]["status"] == after[k]["status"] == "time_limit"]
    for key in both:
        a, b = before[key], after[key]
        for field in sorted(set(a) | set(b)):
            if field in ignored or field.endswith("_s"):
                continue
            if key in limited and field in COUNTS:
                limited_counts += a.get(field) != b.get(field)
                continue
            compared += 1
            if a.get(field) != b.get(field):
                print(key, field, json.dumps(a.get(field)), "->", json.dumps(b.get(field)))
                differences += 1
    print(f"{len(both)} runs in both, {compared} fields compared, {differences} differences; "
          f"{len(limited)} runs time-limited in both ({limited_counts} state counts differ there)")
    return 1 if differences else 0


if __name__ == "__main__":
    args, ignored = sys.argv[1:], set(IGNORED)
    while len(args) > 2 and args[0] == "--ignore":
        ignored.add(args[1])
        args = args[2:]
    if len(args) != 2 or args[0].startswith("--"):
        sys.exit(__doc__)
    sys.exit(main(args[0], args[1], ignored))
