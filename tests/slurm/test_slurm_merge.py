#!/usr/bin/python3
"""scripts/slurm_merge.py on shard folders written by the test itself (no Slurm needed): which
runs each shard owes, and when a shard counts as complete."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MERGE = os.path.join(ROOT, "scripts", "slurm_merge.py")
# 3 sizes x 2 seeds x 2 planners = 12 runs in 5 shards: shards 1 and 2 owe 3 runs, 3-5 owe 2.
SWEEP = ["--shards", "5", "--objects", "4,16,64", "--seeds", "2", "--planners", "idan,lama"]


def order():
    """The sweep's runs in tamp compare's order: sizes, then seeds, then planners (the expected
    lists below are what `tamp compare --shard k/5` runs; the last test checks it with tamp)."""
    return [(p, o, s) for o in (4, 16, 64) for s in (1, 2) for p in ("idan", "lama")]


def line(key):
    planner, objects, seed = key
    return json.dumps({"planner": planner, "objects": objects, "seed": seed, "status": "solved"}) + "\n"


class MergeTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        os.mkdir(os.path.join(self.dir.name, "shards"))

    def tearDown(self):
        self.dir.cleanup()

    def write(self, k, text, suffix=""):
        with open(os.path.join(self.dir.name, "shards", f"shard-{k}.jsonl{suffix}"), "w") as f:
            f.write(text)

    def owed(self, k):
        return [key for i, key in enumerate(order()) if i % 5 == k - 1]

    def write_all(self, skip=()):
        for k in range(1, 6):
            if k not in skip:
                self.write(k, "".join(line(key) for key in self.owed(k)))

    def run_merge(self, action="merge"):
        return subprocess.run([sys.executable, MERGE, action, self.dir.name] + SWEEP,
                              capture_output=True, text=True)

    def missing(self):
        with open(os.path.join(self.dir.name, "missing.txt")) as f:
            return f.read().splitlines()

    def merged_keys(self):
        with open(os.path.join(self.dir.name, "records.jsonl")) as f:
            return [(r["planner"], r["objects"], r["seed"]) for r in map(json.loads, f)]

    def test_complete_sweep_merges_every_run_once(self):
        self.write_all()
        result = self.run_merge()
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(sorted(self.merged_keys()), sorted(order()))
        self.assertEqual(self.missing(), [])
        self.assertEqual(self.run_merge("incomplete").stdout, "\n")

    def test_missing_shard_names_its_runs(self):
        self.write_all(skip=(3,))
        result = self.run_merge()
        self.assertEqual(result.returncode, 4)
        self.assertEqual(self.missing(), ["shard 3 idan objects 4 seed 2",
                                          "shard 3 lama objects 16 seed 2"])
        self.assertEqual(len(self.merged_keys()), 10)
        self.assertEqual(self.run_merge("incomplete").stdout, "3\n")

    def test_partial_file_of_a_killed_task_is_incomplete(self):
        self.write_all(skip=(1, 2, 4))
        self.write(1, line(self.owed(1)[0]), ".part")           # killed after its first run
        self.write(2, "".join(line(k) for k in self.owed(2)))   # complete
        self.write(2, line(self.owed(2)[0]), ".part")           # stale, ignored beside the file
        text = "".join(line(k) for k in self.owed(4))
        self.write(4, text[:-10])                               # a cut last line
        result = self.run_merge()
        self.assertEqual(result.returncode, 4)
        self.assertEqual(self.missing(), [
            "shard 1 lama objects 16 seed 1", "shard 1 idan objects 64 seed 2",
            "shard 4 idan objects 64 seed 1"])
        self.assertIn("shard 1/5 incomplete (1 of 3 records in shard-1.jsonl.part)", result.stderr)
        self.assertEqual(self.run_merge("incomplete").stdout, "1,4\n")

    def test_fewer_records_than_owed_is_incomplete(self):
        self.write_all()
        self.write(2, line(self.owed(2)[0]) + line(self.owed(2)[2]))
        self.assertEqual(self.run_merge().returncode, 4)
        self.assertEqual(self.missing(), ["shard 2 idan objects 16 seed 2"])

    def test_incomplete_shards_as_ranges(self):
        self.write_all(skip=(1, 2, 3, 5))
        self.assertEqual(self.run_merge("incomplete").stdout, "1-3,5\n")

    def test_record_of_another_shard_is_bad_input(self):
        self.write_all()
        self.write(1, "".join(line(k) for k in self.owed(1)) + line(self.owed(2)[0]))
        result = self.run_merge()
        self.assertEqual(result.returncode, 3)
        self.assertIn("shard-1.jsonl:4:", result.stderr)
        self.assertIn("is not a run of this shard", result.stderr)

    def test_duplicate_record_is_bad_input(self):
        self.write_all()
        self.write(3, "".join(line(k) for k in self.owed(3)) + line(self.owed(3)[0]))
        result = self.run_merge()
        self.assertEqual(result.returncode, 3)
        self.assertIn("appears twice", result.stderr)

    @unittest.skipUnless(os.environ.get("TAMP_BINARY"), "TAMP_BINARY (the tamp command) not set")
    def test_shards_written_by_tamp_compare_are_complete(self):
        # The run list rebuilt here must be the one `tamp compare --shard k/n` runs.
        args = ["compare", "--world", "symbolic", "--objects", "4,16,64", "--seeds", "2",
                "--planners", "idan,lama", "--time-limit", "60"]
        for k in range(1, 6):
            out = os.path.join(self.dir.name, "shards", f"shard-{k}.jsonl")
            subprocess.run([os.environ["TAMP_BINARY"]] + args + ["--shard", f"{k}/5", "--out", out],
                           check=True, capture_output=True)
        result = self.run_merge()
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(sorted(self.merged_keys()), sorted(order()))

    def test_bad_command_line(self):
        result = subprocess.run([sys.executable, MERGE, "merge", self.dir.name, "--shards", "0",
                                 "--objects", "4", "--seeds", "1", "--planners", "idan"],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)


if __name__ == "__main__":
    unittest.main()
