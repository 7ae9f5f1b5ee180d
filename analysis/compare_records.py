#!/usr/bin/python3
"""Compares two sets of run records field by field, timing and version fields left out.

    compare_records.py BEFORE_DIR AFTER_DIR

Each directory holds *.jsonl run records; files with the same name are compared record by
record. Prints one line per file (same, or the fields that differ) and exits 1 on a difference.
"""
import json
import pathlib
import sys

# Fields that measure time or memory or name the code version: they differ between any two runs.
IGNORED_SUFFIXES = ("_s",)
IGNORED = {"peak_memory_mb", "code_version"}


def comparable(record):
    out = {}
    for key, value in record.items():
        if key in IGNORED or key.endswith(IGNORED_SUFFIXES):
            continue
        out[key] = comparable(value) if isinstance(value, dict) else value
    return out


def diff(a, b, prefix=""):
    keys = sorted(set(a) | set(b))
    out = []
    for k in keys:
        va, vb = a.get(k, "<missing>"), b.get(k, "<missing>")
        if isinstance(va, dict) and isinstance(vb, dict):
            out += diff(va, vb, prefix + k + ".")
        elif va != vb:
            out.append(f"{prefix}{k}: {va} -> {vb}")
    return out


def records(path):
    return [comparable(json.loads(line)) for line in path.read_text().splitlines() if line.strip()]


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    before, after = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    differing = 0
    for f in sorted(before.glob("*.jsonl")):
        g = after / f.name
        if not g.exists():
            print(f"{f.name}: missing in {after}")
            differing += 1
            continue
        ra, rb = records(f), records(g)
        lines = [f"record count {len(ra)} -> {len(rb)}"] if len(ra) != len(rb) else []
        for a, b in zip(ra, rb):
            lines += diff(a, b)
        status = ra[0].get("status", "?") if ra else "?"
        print(f"{f.name}: " + ("same" + f" ({status})" if not lines else "; ".join(lines)))
        differing += bool(lines)
    print(f"{differing} of {len(list(before.glob('*.jsonl')))} files differ")
    return 1 if differing else 0


if __name__ == "__main__":
    sys.exit(main())
