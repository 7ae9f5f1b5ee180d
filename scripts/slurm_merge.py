#!/usr/bin/python3
"""Merges the shard files of a sweep submitted by scripts/slurm_sweep.sh and says which runs are
missing.

`tamp compare --shard k/n` runs every n-th run of the sweep's list, sizes x seeds 1..S x
planners in that order, starting at the k-th; this script rebuilds the same list to know which
runs each shard owes. A shard is complete when its file `shards/shard-K.jsonl` holds one valid
record (JSON object) per line and exactly the runs the shard owes. A missing file, a partial
one (`.part`: its task was killed, timed out or ran out of memory), a truncated last line or too
few records make the shard incomplete; slurm_sweep.sh resubmit runs those shards again.

  slurm_merge.py merge DIR --shards N --objects 4,8 --seeds S --planners idan,lama
      concatenates the complete shards, in shard order, into DIR/records.jsonl, writes the runs
      still missing into DIR/missing.txt (one line each: shard, planner, objects, seed) and prints
      them; exit 0 when the sweep is complete, 4 when runs are missing
  slurm_merge.py incomplete DIR --shards N ...
      prints the incomplete shards' numbers as sbatch --array takes them, e.g. 2,5-7 (an empty
      line: none); exit 0

Exit codes: 0 as above, 2 bad command line, 3 a shard holds something that is not a run record of
this sweep (a record the shard does not owe, or a duplicate), 4 runs are missing.
"""
import argparse
import json
import os
import sys

EXIT_USAGE, EXIT_BAD_INPUT, EXIT_INCOMPLETE = 2, 3, 4


class BadShard(Exception):
    pass


def sizes(text):
    values = [int(v) for v in text.split(",") if v]
    if not values or min(values) < 0:
        raise argparse.ArgumentTypeError(f"{text}: expected a comma-separated list of sizes")
    return values


def names(text):
    values = [v for v in text.split(",") if v]
    if not values:
        raise argparse.ArgumentTypeError(f"{text}: expected a comma-separated list of planners")
    return values


def positive(text):
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"{text}: expected a positive integer")
    return value


def owed_runs(args):
    """Shard number -> the (planner, objects, seed) keys it runs, in tamp compare's order."""
    owed = {k: [] for k in range(1, args.shards + 1)}
    index = 0
    for objects in args.objects:
        for seed in range(1, args.seeds + 1):
            for planner in args.planners:
                owed[index % args.shards + 1].append((planner, objects, seed))
                index += 1
    return owed


def shard_path(directory, k):
    return os.path.join(directory, "shards", f"shard-{k}.jsonl")


def read_shard(path, owed):
    """The shard's text and the keys of its records; raises BadShard on a foreign record."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    keys = []
    for number, line in enumerate(text.splitlines(keepends=True), start=1):
        if not line.endswith("\n"):
            break  # a truncated last line: the task died while writing it
        if not line.strip():
            continue
        try:
            record = json.loads(line)
            key = (record["planner"], record["objects"], record["seed"])
        except (ValueError, KeyError, TypeError):
            break  # a line cut by a kill and followed by a later append: count what precedes it
        if key not in owed:
            raise BadShard(f"{path}:{number}: {key} is not a run of this shard")
        if key in keys:
            raise BadShard(f"{path}:{number}: {key} appears twice")
        keys.append(key)
    return text, keys


def examine(args):
    """For every shard: (complete?, text if complete, the keys it still owes, a note)."""
    result = {}
    for k, owed in owed_runs(args).items():
        final, partial = shard_path(args.dir, k), shard_path(args.dir, k) + ".part"
        path = final if os.path.exists(final) else partial if os.path.exists(partial) else None
        if path is None:
            result[k] = (False, None, owed, "no file")
            continue
        text, keys = read_shard(path, set(owed))
        missing = [key for key in owed if key not in keys]
        note = f"{len(keys)} of {len(owed)} records in {os.path.basename(path)}"
        complete = not missing and path == final
        result[k] = (complete, text if complete else None, missing, note)
    return result


def merge(args):
    shards = examine(args)
    merged = os.path.join(args.dir, "records.jsonl")
    with open(merged + ".tmp", "w", encoding="utf-8") as out:
        for k in sorted(shards):
            if shards[k][0]:
                out.write(shards[k][1])
    os.replace(merged + ".tmp", merged)
    lines = []
    for k in sorted(shards):
        complete, _, missing, note = shards[k]
        if not complete:
            print(f"shard {k}/{args.shards} incomplete ({note})", file=sys.stderr)
            lines += [f"shard {k} {p} objects {o} seed {s}" for p, o, s in missing]
    with open(os.path.join(args.dir, "missing.txt"), "w", encoding="utf-8") as f:
        f.writelines(line + "\n" for line in lines)
    for line in lines:
        print("missing:", line, file=sys.stderr)
    total = sum(len(v) for v in owed_runs(args).values())
    done = sum(len(owed_runs(args)[k]) for k in shards if shards[k][0])
    print(f"{merged}: {done} of {total} runs from "
          f"{sum(1 for s in shards.values() if s[0])} of {args.shards} shards"
          + ("" if not lines else f"; {len(lines)} missing (listed in missing.txt)"))
    return EXIT_INCOMPLETE if lines else 0


def ranges(numbers):
    """[1, 2, 3, 5] -> "1-3,5": sbatch --array's form, short for long lists."""
    parts, start = [], None
    for i, n in enumerate(numbers):
        start = n if start is None else start
        if i + 1 == len(numbers) or numbers[i + 1] != n + 1:
            parts.append(str(n) if start == n else f"{start}-{n}")
            start = None
    return ",".join(parts)


def incomplete(args):
    print(ranges([k for k, s in sorted(examine(args).items()) if not s[0]]))
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("action", choices=["merge", "incomplete"])
    parser.add_argument("dir", help="the sweep's records folder")
    parser.add_argument("--shards", type=positive, required=True)
    parser.add_argument("--objects", type=sizes, required=True)
    parser.add_argument("--seeds", type=positive, required=True)
    parser.add_argument("--planners", type=names, required=True)
    args = parser.parse_args()  # exits 2 on a bad command line
    try:
        return merge(args) if args.action == "merge" else incomplete(args)
    except BadShard as e:
        print(f"slurm_merge: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as e:
        print(f"slurm_merge: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT


if __name__ == "__main__":
    sys.exit(main())
