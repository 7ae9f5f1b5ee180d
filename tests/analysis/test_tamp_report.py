#!/usr/bin/python3
"""Tests of analysis/tamp_report.py on SYNTHETIC run records generated here (not real runs:
those come from `tamp run` / `tamp compare`). Deterministic (seeded noise) and fast."""

import csv
import importlib.util
import json
import math
import os
import random
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.normpath(os.path.join(HERE, "..", "..", "analysis", "tamp_report.py"))
PAPER = os.environ.get(
    "TAMP_PAPER_TABLES",
    os.path.join(os.path.dirname(__file__), "..", "..", "analysis", "paper_tables.json"),
)
PYTHON = "/usr/bin/python3"  # Debian's, the one that sees matplotlib (BUILD.md)

sys.path.insert(0, os.path.dirname(SCRIPT))  # the script's own modules, as when it is run
spec = importlib.util.spec_from_file_location("tamp_report", SCRIPT)
tamp_report = importlib.util.module_from_spec(spec)
spec.loader.exec_module(tamp_report)


def synthetic_record(**overrides):
    """One schema-2 record with every field present; overrides set what a test cares about.
    tp_core_s follows tp_time_s (no KB time) unless a test sets it."""
    rec = {"schema": 2, "code_version": "synthetic-fixture", "domain": "clutter",
           "planner": "idan", "planner_options": {}, "world": "symbolic", "objects": 4, "seed": 0,
           "failures": False, "status": "solved", "depth": 1, "retry_graphs": 0,
           "tp_time_s": 0.01, "tp_graph_s": 0.004, "tp_search_s": 0.006, "tp_grounding_s": 0.0,
           "replans": 0, "mp_time_s": 0.0, "mp_attempts": 0, "executions": 0,
           "execution_failures": 0, "objects_rearranged": 0, "blocking_set_size": 0,
           "states_expanded": 0, "states_generated": 0, "peak_memory_mb": 10.0, "wall_time_s": 0.02,
           "kb_time_s": 0.0, "plans": 0, "hyperarcs_evaluated": 0, "states_registered": 0,
           "reachable_states": -1, "error": ""}
    rec.update(overrides)
    rec.setdefault("tp_core_s", rec["tp_time_s"] - rec["kb_time_s"])
    return rec


def schema1_record(**overrides):
    """A record as schema 1 wrote it (no core/KB split, PDDL's plans in `depth`)."""
    rec = synthetic_record(**overrides)
    for field in ("tp_core_s", "kb_time_s", "plans", "hyperarcs_evaluated", "states_registered",
                  "reachable_states", "error"):
        del rec[field]
    rec["schema"] = 1
    return rec


def power_law_records(planner, exponent, seeds=5, noise=0.05, rng_seed=1, sizes=None):
    """Synthetic sweep with tp = 0.001 * x^exponent * (1 + small seeded noise), x = objects =
    d for TMP-IDAN; a PDDL planner registers 10 * objects states and spends half its TP searching."""
    rng = random.Random(rng_seed)
    recs = []
    idan = planner.startswith("idan")
    for objects in sizes or (4, 8, 16, 32, 64, 128):
        for seed in range(seeds):
            tp = 0.001 * objects ** exponent * math.exp(rng.gauss(0.0, noise))
            recs.append(synthetic_record(planner=planner, objects=objects, seed=seed,
                                         depth=objects if idan else 0, plans=0 if idan else 1,
                                         states_registered=0 if idan else 10 * objects,
                                         tp_time_s=tp, tp_graph_s=tp / 2, tp_search_s=tp / 2,
                                         mp_attempts=3 * objects, executions=objects + 1))
    return recs


def write_jsonl(path, records):
    with open(path, "w", encoding="utf-8") as f:
        for r in records:
            f.write(json.dumps(r) + "\n")
    return path


def read_text(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def run_script(*args):
    return subprocess.run([PYTHON, SCRIPT, *args], capture_output=True, text=True, timeout=120)


class FitTest(unittest.TestCase):
    def test_exact_power_law(self):
        fit = tamp_report.fit_power_law([1, 2, 4, 8], [3 * x ** 1.5 for x in [1, 2, 4, 8]])
        self.assertAlmostEqual(fit["slope"], 1.5, places=12)
        self.assertAlmostEqual(fit["intercept"], math.log10(3), places=12)
        self.assertAlmostEqual(fit["slope_se"], 0.0, places=9)

    def test_nonpositive_values_are_ignored_and_counted(self):
        fit = tamp_report.fit_power_law([0, 1, 2, 4, 8], [1, 0, 2, 4, 8])
        self.assertEqual(fit["n_ignored_nonpositive"], 2)
        self.assertEqual(fit["n_points"], 3)
        self.assertAlmostEqual(fit["slope"], 1.0, places=12)

    def test_single_x_value_is_not_fitted(self):
        fit = tamp_report.fit_power_law([1, 1, 1], [0.1, 0.2, 0.3])
        self.assertIsNone(fit["slope"])
        self.assertIn("not fitted", fit["note"])

    def test_slope_and_se_agree_with_numpy(self):
        import numpy
        rng = random.Random(7)
        xs = [x for x in (2, 4, 8, 16, 32) for _ in range(3)]
        ys = [0.01 * x ** 1.2 * math.exp(rng.gauss(0, 0.2)) for x in xs]
        fit = tamp_report.fit_power_law(xs, ys)
        coef, cov = numpy.polyfit(numpy.log10(xs), numpy.log10(ys), 1, cov=True)
        self.assertAlmostEqual(fit["slope"], coef[0], places=10)
        self.assertAlmostEqual(fit["intercept"], coef[1], places=10)
        self.assertAlmostEqual(fit["slope_se"], math.sqrt(cov[0][0]), places=10)

    def test_nlogn_reference_slope_is_above_one(self):
        s = tamp_report.nlogn_reference_slope([4, 8, 16, 32, 64])
        self.assertGreater(s, 1.1)
        self.assertLess(s, 1.5)


class RecordsFolderTest(unittest.TestCase):
    """A temporary folder for synthetic record files (self.dir) and a report folder in it."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="synthetic_records_")
        self.dir = self.tmp.name
        self.out = os.path.join(self.dir, "out")

    def tearDown(self):
        self.tmp.cleanup()


class ReportTest(RecordsFolderTest):
    def test_fitted_slopes_recover_the_exponents(self):
        # Two shards, as a sweep split by --shard would write them.
        a = write_jsonl(os.path.join(self.dir, "synthetic_idan.jsonl"), power_law_records("idan", 1.0))
        b = write_jsonl(os.path.join(self.dir, "synthetic_astar.jsonl"),
                        power_law_records("astar-ff", 1.5, rng_seed=2))
        res = run_script(a, b, "--out", self.out)
        self.assertEqual(res.returncode, 0, res.stderr)
        with open(os.path.join(self.out, "fits.json")) as f:
            fits = {(x["planner"], x["x"]): x for x in json.load(f)["fits"]}
        for planner, exponent, xs in (("idan", 1.0, ("d", "objects")),
                                      ("astar-ff", 1.5, ("states", "objects"))):
            for x in xs:
                fit = fits[(planner, x)]
                self.assertAlmostEqual(fit["slope"], exponent, delta=0.05, msg=(planner, x))
                self.assertLess(fit["slope_se"], 0.05)
                self.assertEqual(fit["n_points"], 30)
                self.assertEqual(fit["n_censored"], 0)
        self.assertAlmostEqual(fits[("idan", "d")]["intercept"], -3.0, delta=0.1)
        self.assertEqual(fits[("astar-ff", "states")]["y"], "tp_search_s")
        self.assertNotIn(("astar-ff", "d"), fits)  # PDDL has plans, not a network depth
        report = read_text(os.path.join(self.out, "report.md"))
        self.assertIn("## Claims", report)
        self.assertRegex(report, r"idan, TP vs d: slope 1\.\d\d ± 0\.\d\d .*consistent within 2 SE with .*linear")
        self.assertRegex(report, r"astar-ff, search time vs states: slope 1\.\d\d ± 0\.\d\d .*not consistent")

    def test_plots_are_written(self):
        path = write_jsonl(os.path.join(self.dir, "synthetic.jsonl"),
                           power_law_records("idan", 1.0) + power_law_records("astar-ff", 1.5))
        res = run_script(path, "--out", self.out)
        self.assertEqual(res.returncode, 0, res.stderr)
        for name in ("tp_vs_d", "tp_vs_objects", "search_vs_states", "mp_vs_d"):
            for ext in ("png", "pdf"):
                p = os.path.join(self.out, f"{name}_clutter_symbolic.{ext}")
                self.assertTrue(os.path.isfile(p), p)
                self.assertGreater(os.path.getsize(p), 1000, p)

    def hand_fixture(self):
        """Small hand-made fixture: idan at 4 objects (3 seeds, one unsolved) and 8 objects."""
        return [
            synthetic_record(objects=4, seed=0, depth=1, tp_time_s=0.01, mp_attempts=10, objects_rearranged=1),
            synthetic_record(objects=4, seed=1, depth=3, tp_time_s=0.03, mp_attempts=20, objects_rearranged=2),
            synthetic_record(objects=4, seed=2, depth=9, tp_time_s=5.0, status="time_limit"),
            synthetic_record(objects=8, seed=0, depth=5, tp_time_s=0.05, mp_attempts=40, objects_rearranged=4),
            synthetic_record(planner="astar-ff", objects=4, seed=0, depth=0, plans=1, tp_time_s=0.2,
                             kb_time_s=0.01, tp_graph_s=0.0, tp_grounding_s=0.14, tp_search_s=0.05),
        ]

    def test_table_means_counts_and_unsolved(self):
        path = write_jsonl(os.path.join(self.dir, "synthetic_small.jsonl"), self.hand_fixture())
        res = run_script(path, "--out", self.out, "--no-plots")
        self.assertEqual(res.returncode, 0, res.stderr)
        with open(os.path.join(self.out, "table_clutter_symbolic.csv")) as f:
            rows = {(r["planner"], int(r["objects"])): r for r in csv.DictReader(f)}
        r = rows[("idan", 4)]
        self.assertEqual((r["runs"], r["solved"], r["unsolved_statuses"]), ("3", "2", "time_limit=1"))
        self.assertAlmostEqual(float(r["depth_mean"]), 2.0)  # the unsolved run's d=9 is not averaged
        self.assertAlmostEqual(float(r["depth_sd"]), math.sqrt(2.0))
        self.assertAlmostEqual(float(r["tp_time_s_mean"]), 0.02)
        self.assertAlmostEqual(float(r["mp_attempts_mean"]), 15.0)
        self.assertEqual(rows[("idan", 8)]["depth_sd"], "")  # one run: no sd
        md = read_text(os.path.join(self.out, "table_clutter_symbolic.md"))
        self.assertIn("| 4 | 2/3 | 2 ± 1.41 | 0.02 ± 0.0141 |", md)
        self.assertIn("idan at 4 objects: 1× time_limit", md)
        self.assertIn("| 8 | 1/1 | 5 |", md)
        self.assertIn("| astar-ff | 4 | 1/1 | 0.2 | 0.19 | 0.01 | — | 0.14 | 0.05 |", md)
        # The unsolved run counts in the median as "at least 5 s": the middle of 0.01, 0.03, >=5 is exact.
        full_row = next(l for l in md.splitlines() if l.startswith("| 4 | 2/3 | 2 ± 1.41"))
        self.assertIn("| 0.03 | ", full_row.split("2 ± 1.41")[1])
        self.assertIn("| 4 | 2/3, 30.0 ms | 1/1, 200.0 ms |", md)  # the compact table
        self.assertIn("astar-ff: Avg. plans", md)
        self.assertIn("2/3", res.stdout)  # the table is printed too

    def test_old_status_spellings_read_as_the_run_record_ones(self):
        path = write_jsonl(os.path.join(self.dir, "synthetic_old.jsonl"),
                           [synthetic_record(status="timeout"), synthetic_record(seed=1),
                            synthetic_record(seed=2, status="memory-limit")])
        records = tamp_report.read_records([path])
        self.assertEqual([r["status"] for r in records], ["time_limit", "solved", "memory_limit"])

    def test_paper_block_is_labelled(self):
        path = write_jsonl(os.path.join(self.dir, "synthetic_small.jsonl"), self.hand_fixture())
        res = run_script(path, "--out", self.out, "--no-plots", "--paper", PAPER)
        self.assertEqual(res.returncode, 0, res.stderr)
        md = read_text(os.path.join(self.out, "table_clutter_symbolic.md"))
        self.assertIn("paper: TP [s]", md)
        self.assertIn("| 64 | — |", md)  # a paper-only size shows our blocks as empty
        self.assertIn("0.66", md)
        self.assertIn("not measured here", md)
        fits = json.loads(read_text(os.path.join(self.out, "fits.json")))["fits"]
        paper = {f["x"]: f for f in fits if f["planner"] == "paper Table 2"}
        self.assertEqual(paper["d"]["n_points"], 8)
        self.assertAlmostEqual(paper["d"]["slope"], 0.88, delta=0.01)  # the paper's 8 means

    def test_hanoi_policies_resets_and_scenes_are_series_of_their_own(self):
        recs = [synthetic_record(domain="hanoi", objects=n, seed=1, depth=2 ** n - 1,
                                 tp_time_s=1e-5 * (2 ** n - 1) ** k,
                                 planner_options={"policy": policy, "network_reset": reset})
                for n in (3, 4, 5, 6)
                for policy, reset, k in (("schedule", "in-place", 1), ("uniform", "in-place", 2),
                                         ("schedule", "replay-all", 1.5))]
        recs += [synthetic_record(domain="hanoi", objects=n, seed=1, depth=2 ** n - 1,
                                  tp_time_s=1e-5 * (2 ** n - 1) ** 0.5,
                                  planner_options={"policy": "schedule", "scene": "blocking"})
                 for n in (3, 4, 5)]
        path = write_jsonl(os.path.join(self.dir, "synthetic_hanoi.jsonl"), recs)
        res = run_script(path, "--out", self.out, "--no-plots")
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertNotIn("averaged together", res.stderr)
        fits = json.loads(read_text(os.path.join(self.out, "fits.json")))["fits"]
        slopes = {f["planner"]: f["slope"] for f in fits if f["x"] == "d"}
        self.assertEqual(set(slopes), {"idan (schedule)", "idan (uniform)",
                                       "idan (schedule, replay-all)", "idan (schedule, blocking)"})
        self.assertAlmostEqual(slopes["idan (schedule, blocking)"], 0.5, places=9)
        self.assertAlmostEqual(slopes["idan (schedule)"], 1.0, places=9)
        self.assertAlmostEqual(slopes["idan (uniform)"], 2.0, places=9)
        self.assertAlmostEqual(slopes["idan (schedule, replay-all)"], 1.5, places=9)

    def test_zero_times_are_ignored_in_fits_and_said(self):
        recs = power_law_records("idan", 1.0, seeds=2)
        recs[0]["tp_time_s"] = 0.0  # a run faster than the timer
        path = write_jsonl(os.path.join(self.dir, "synthetic_zero.jsonl"), recs)
        res = run_script(path, "--out", self.out, "--no-plots")
        self.assertEqual(res.returncode, 0, res.stderr)
        fits = json.loads(read_text(os.path.join(self.out, "fits.json")))["fits"]
        self.assertEqual([f["n_ignored_nonpositive"] for f in fits], [1, 1])
        self.assertEqual([f["x"] for f in fits], ["d", "objects"])
        self.assertIn("1 runs with non-positive values ignored", res.stdout)

    def test_mixed_worlds_and_failures_are_kept_apart(self):
        recs = [synthetic_record(world="geometric", seed=1),
                synthetic_record(failures=True, seed=2), synthetic_record(seed=3)]
        path = write_jsonl(os.path.join(self.dir, "synthetic_mixed.jsonl"), recs)
        res = run_script(path, "--out", self.out, "--no-plots")
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertTrue(os.path.isfile(os.path.join(self.out, "table_clutter_geometric.md")))
        md = read_text(os.path.join(self.out, "table_clutter_symbolic.md"))
        self.assertIn("idan +failures: solved", md)
        self.assertIn("idan -failures: solved", md)


class CensoredRunsTest(RecordsFolderTest):
    """Unsolved runs are never dropped: medians count them as lower bounds, fits against objects
    treat them as censored, the counts are stated, and plots mark them."""

    def test_median_is_a_lower_bound_when_censored_runs_reach_the_middle(self):
        runs = [{"tp_time_s": 1.0, "status": "solved"}, {"tp_time_s": 3.0, "status": "time_limit"},
                {"tp_time_s": 3.0, "status": "time_limit"}]
        self.assertEqual(tamp_report.censored_median(runs, "tp_time_s"), (3.0, True))
        runs[2] = {"tp_time_s": 2.0, "status": "solved"}
        self.assertEqual(tamp_report.censored_median(runs, "tp_time_s"), (2.0, False))

    def test_tobit_recovers_the_slope_that_survivorship_biases(self):
        # tp = 1e-4 * x^2, censored at a 0.3 s limit: solved-only OLS sees the runs below the limit
        # at the largest sizes and flattens; the censored fit keeps the exponent.
        rng = random.Random(3)
        xs, ys, cens = [], [], []
        for x in (4, 8, 16, 32, 64, 128):
            for _ in range(6):
                t = 1e-4 * x ** 2 * math.exp(rng.gauss(0.0, 0.5))
                xs.append(x)
                ys.append(min(t, 0.3))
                cens.append(t > 0.3)
        self.assertGreater(sum(cens), 5)
        tobit = tamp_report.tobit_power_law(xs, ys, cens)
        solved = tamp_report.fit_power_law([x for x, c in zip(xs, cens) if not c],
                                           [y for y, c in zip(ys, cens) if not c])
        self.assertEqual(tobit["method"], "Tobit")
        self.assertAlmostEqual(tobit["slope"], 2.0, delta=2.5 * tobit["slope_se"])
        self.assertLess(solved["slope"], tobit["slope"] - 0.1)

    def test_tobit_without_censoring_is_ols(self):
        xs = [2, 4, 8, 16, 32]
        ys = [0.1 * x * (1.1 if i % 2 else 0.9) for i, x in enumerate(xs)]
        tobit = tamp_report.tobit_power_law(xs, ys, [False] * 5)
        ols = tamp_report.fit_power_law(xs, ys)
        self.assertEqual(tobit["slope"], ols["slope"])

    def test_time_limited_and_failed_runs_are_counted_shown_and_fitted(self):
        recs = power_law_records("astar-ff", 2.0, seeds=3, sizes=(4, 8, 16, 32))
        recs += [synthetic_record(planner="astar-ff", objects=64, seed=s, status="time_limit",
                                  tp_time_s=3.0, states_registered=5000) for s in range(3)]
        recs.append(synthetic_record(planner="astar-ff", objects=32, seed=9, status="internal_error",
                                     tp_time_s=0.0, error="std::bad_alloc"))
        path = write_jsonl(os.path.join(self.dir, "synthetic_censored.jsonl"), recs)
        res = run_script(path, "--out", self.out)
        self.assertEqual(res.returncode, 0, res.stderr)
        md = read_text(os.path.join(self.out, "table_clutter_symbolic.md"))
        self.assertIn("| 64 | 0/3 | — |", md)
        self.assertIn("≥ 3", md)
        self.assertIn("astar-ff at 64 objects: 3× time_limit", md)
        self.assertIn("astar-ff at 32 objects: 1× internal_error", md)
        self.assertIn("| 32 | 3/4 |", md)
        fits = {f["x"]: f for f in json.loads(read_text(os.path.join(self.out, "fits.json")))["fits"]}
        self.assertEqual(fits["objects"]["method"], "Tobit")
        self.assertEqual(fits["objects"]["n_censored"], 4)  # the error run ran 0 s: ignored as <= 0
        self.assertEqual(fits["objects"]["n_ignored_nonpositive"], 1)
        self.assertEqual(fits["states"]["n_unsolved_excluded"], 4)
        self.assertIn("treated as censored (Tobit)", res.stdout)
        self.assertIn("solved runs only, 4 unsolved runs left out", res.stdout)
        self.assertTrue(os.path.isfile(os.path.join(self.out, "search_vs_states_clutter_symbolic.png")))

    def test_schema1_records_stay_readable(self):
        recs = [schema1_record(planner="astar-ff", depth=2, states_expanded=7, seed=1),
                schema1_record(planner="idan", depth=3, states_expanded=5, seed=1)]
        path = write_jsonl(os.path.join(self.dir, "synthetic_schema1.jsonl"), recs)
        res = run_script(path, "--out", self.out, "--no-plots")
        self.assertEqual(res.returncode, 0, res.stderr)
        with open(os.path.join(self.out, "table_clutter_symbolic.csv")) as f:
            rows = {r["planner"]: r for r in csv.DictReader(f)}
        self.assertEqual(float(rows["astar-ff"]["plans_mean"]), 2.0)
        self.assertEqual(float(rows["idan"]["depth_mean"]), 3.0)
        fits = {(f["planner"], f["x"]): f for f in
                json.loads(read_text(os.path.join(self.out, "fits.json")))["fits"]}
        self.assertIn("do not record states_registered", fits[("astar-ff", "states")]["note"])


class CompactTableTest(RecordsFolderTest):
    """The compact table (objects x planners, `k/n, median TP`) beside the full Table 2: every run
    counted, censored medians marked `≥`, sizes a planner did not run shown as `—`."""

    def test_seconds_read_with_their_unit(self):
        self.assertEqual(tamp_report.fmt_seconds(6.2e-6), "6 µs")
        self.assertEqual(tamp_report.fmt_seconds(9.194e-4), "919 µs")
        self.assertEqual(tamp_report.fmt_seconds(1.7e-3), "1.7 ms")
        self.assertEqual(tamp_report.fmt_seconds(0.328), "328.0 ms")
        self.assertEqual(tamp_report.fmt_seconds(3.0249), "3.02 s")
        self.assertEqual(tamp_report.fmt_seconds(None), "—")

    def sweep(self):
        recs = []
        for objects, tp in ((4, 2e-5), (8, 4e-5), (16, 8e-5)):
            recs += [synthetic_record(planner="idan", objects=objects, seed=s, depth=objects,
                                      tp_time_s=tp * (1 + s)) for s in range(3)]
        # gbfs: all solved at 4; at 8 one run hits the limit above the solved two (exact median);
        # at 16 two of three hit it (the median is a lower bound); 32 only gbfs ran, one error run.
        solved, limited = "solved", "time_limit"
        for objects, runs in ((4, [(solved, 1e-3), (solved, 2e-3), (solved, 3e-3)]),
                              (8, [(solved, 0.1), (solved, 0.2), (limited, 3.01)]),
                              (16, [(solved, 0.5), (limited, 3.02), (limited, 3.05)]),
                              (32, [(limited, 3.1), (limited, 3.2), ("internal_error", 0.0)])):
            recs += [synthetic_record(planner="gbfs-ff", objects=objects, seed=s, status=status,
                                      plans=1, tp_time_s=tp, states_registered=100)
                     for s, (status, tp) in enumerate(runs)]
        return recs

    def test_cells_count_every_run_and_mark_censored_medians(self):
        path = write_jsonl(os.path.join(self.dir, "synthetic_compact.jsonl"), self.sweep())
        res = run_script(path, "--out", self.out, "--no-plots")
        self.assertEqual(res.returncode, 0, res.stderr)
        md = read_text(os.path.join(self.out, "table_clutter_symbolic.md"))
        self.assertIn("| objects | idan | gbfs-ff |", md)
        self.assertIn("| 4 | 3/3, 40 µs | 3/3, 2.0 ms |", md)
        self.assertIn("| 8 | 3/3, 80 µs | 2/3, 200.0 ms |", md)
        self.assertIn("| 16 | 3/3, 160 µs | 1/3, ≥ 3.02 s |", md)
        self.assertIn("| 32 | — | 0/3, ≥ 3.10 s |", md)
        # beside the full table, in the table file and in the report, the compact one first
        self.assertLess(md.index("median TP over all runs"), md.index("Table 2 layout"))
        report = read_text(os.path.join(self.out, "report.md"))
        self.assertIn("| 16 | 3/3, 160 µs | 1/3, ≥ 3.02 s |", report)

    def test_compact_cells_are_the_full_tables_numbers(self):
        series = tamp_report.split_by_group(self.sweep())[("clutter", "symbolic")]
        full, summaries = tamp_report.table2_markdown("clutter", "symbolic", series, None)
        compact = tamp_report.compact_markdown("clutter", "symbolic", summaries)

        def table(markdown):
            lines = [l for l in markdown.splitlines() if l.startswith("| ")]
            header = [c.strip() for c in lines[0].strip("|").split("|")]
            return [dict(zip(header, (c.strip() for c in l.strip("|").split("|"))))
                    for l in lines[1:]]

        def seconds(text):  # "≥ 3.02 s" -> (3.02, True)
            bound = text.startswith("≥ ")
            number, unit = text.removeprefix("≥ ").split(" ")
            return float(number) * {"µs": 1e-6, "ms": 1e-3, "s": 1.0}[unit], bound

        cells = 0
        for full_row, row in zip(table(full), table(compact)):
            self.assertEqual(full_row["Objects"], row["objects"])
            for name in summaries:
                if row[name] == "—":
                    self.assertEqual(full_row[f"{name}: solved"], "—")
                    continue
                solved, median = row[name].split(", ")
                self.assertEqual(solved, full_row[f"{name}: solved"])
                value, bound = seconds(median)
                full_median = full_row[f"{name}: TP median, all runs"]
                self.assertEqual(bound, full_median.startswith("≥ "))
                self.assertAlmostEqual(value, float(full_median.removeprefix("≥ ")),
                                       delta=0.01 * value)
                cells += 1
        self.assertEqual(cells, 7)


def table_rows(md, first_header):
    """{first cell: [cells]} of the markdown table whose header starts with `first_header`."""
    lines = md.splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith(f"| {first_header} |"))
    header = [c.strip() for c in lines[start].strip("|").split("|")]
    rows = {}
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split("|")]
        rows[cells[0]] = dict(zip(header, cells))
    return rows


def section(md, title_part):
    """The report section whose ### title contains title_part (up to the next ###)."""
    start = md.index(title_part)
    end = md.find("\n### ", start)
    return md[start:] if end < 0 else md[start:end]


class PaperLayoutsTest(RecordsFolderTest):
    """The paper's other tables (hanoi_av, kitchen, the multi-robot ones, module tables) from
    hand-made records whose means are known."""

    def report(self, records):
        path = write_jsonl(os.path.join(self.dir, "synthetic_layouts.jsonl"), records)
        res = run_script(path, "--out", self.out, "--no-plots", "--paper", PAPER)
        self.assertEqual(res.returncode, 0, res.stderr)
        return read_text(os.path.join(self.out, "report.md"))

    @staticmethod
    def arms(right, left):
        return [{"agent": "right_arm", "mp_time_s": right[0], "mp_attempts": right[1]},
                {"agent": "left_arm", "mp_time_s": left[0], "mp_attempts": left[1]}]

    def test_hanoi_per_arm_means_and_the_paper_row(self):
        recs = [synthetic_record(domain="hanoi", objects=3, seed=1, depth=7, objects_rearranged=7,
                                 tp_time_s=1.0, agents=self.arms((2.0, 10), (4.0, 20))),
                synthetic_record(domain="hanoi", objects=3, seed=2, depth=9, objects_rearranged=7,
                                 tp_time_s=3.0, agents=self.arms((4.0, 30), (6.0, 40))),
                synthetic_record(domain="hanoi", objects=3, seed=3, status="depth_limit", depth=99,
                                 tp_time_s=50.0, agents=self.arms((99.0, 99), (99.0, 99)))]
        rows = table_rows(section(self.report(recs), "(hanoi_av)"), "Disks")
        row = rows["3"]
        self.assertEqual(row["idan: solved"], "2/3")  # the unsolved run counted, not averaged
        self.assertEqual(row["idan: d (PDDL: plans)"], "8 ± 1.41")
        self.assertEqual(row["idan: TP [s]"], "2 ± 1.41")
        self.assertEqual(row["idan: right MP [s]"], "3 ± 1.41")
        self.assertEqual(row["idan: left MP attempts"], "30 ± 14.1")
        self.assertEqual(row["paper: d"], "16.7 ± 3.51")
        self.assertEqual(rows["6"]["paper: TP [s]"], "59.7")  # a paper-only size
        self.assertEqual(rows["6"]["idan: solved"], "—")

    def test_a_figure_a_record_lacks_is_said_not_filled(self):
        md = section(self.report([synthetic_record(domain="hanoi", objects=3)]), "(hanoi_av)")
        self.assertEqual(table_rows(md, "Disks")["3"]["idan: right MP [s]"], "not recorded")
        self.assertIn("do not carry", md)

    def test_kitchen_modules_and_agents_beside_the_paper(self):
        agents = self.arms((1.0, 5), (2.0, 6)) + [{"agent": "base", "mp_time_s": 0.5,
                                                   "mp_attempts": 7}]
        recs = [synthetic_record(domain="kitchen", objects=2, depth=2, tp_graph_s=0.25,
                                 tp_search_s=0.5, agents=agents),
                synthetic_record(domain="kitchen", planner="lama", objects=2, depth=0, plans=3,
                                 tp_grounding_s=0.125, tp_search_s=1.0, agents=agents)]
        row = table_rows(section(self.report(recs), "kitchen table"), "Diners")["2"]
        self.assertEqual(row["idan: AND/OR graph (PDDL: grounding) [s]"], "0.25")
        self.assertEqual(row["lama: AND/OR graph (PDDL: grounding) [s]"], "0.125")
        self.assertEqual(row["lama: d (PDDL: plans)"], "3")
        self.assertEqual(row["idan: MP base [s]"], "0.5")
        self.assertEqual(row["lama: attempts left"], "6")
        self.assertEqual(row["paper: AND/OR graph [s]"], "7.78 ± 0.47")
        self.assertEqual(row["paper: attempts base"], "57.8 ± 1.62")

    def test_multi_robot_tables_per_robot_and_joint_search_not_split(self):
        def robots(d1, d2):
            return [{"robot": "robot1", "depth": d1, "tp_time_s": 0.1 * d1, "mp_time_s": 1.0,
                     "mp_attempts": 4, "objects_rearranged": d1 - 1},
                    {"robot": "robot2", "depth": d2, "tp_time_s": 0.1 * d2, "mp_time_s": 2.0,
                     "mp_attempts": 8, "objects_rearranged": d2 - 1}]
        recs = [synthetic_record(domain="multi_clutter", objects=6, seed=s, robots=robots(s, 2 * s),
                                 allocation={"method": "utility"}) for s in (1, 3)]
        recs.append(synthetic_record(domain="multi_clutter", planner="gbfs-ff", objects=6,
                                     robots=robots(0, 0), allocation={"method": "search"}))
        md = self.report(recs)
        r1 = table_rows(section(md, "(table1_multi_R1)"), "Objects")["6"]
        r2 = table_rows(section(md, "(table2_multi_R2)"), "Objects")["6"]
        self.assertEqual(r1["idan: d"], "2 ± 1.41")
        self.assertEqual(r2["idan: d"], "4 ± 2.83")
        self.assertEqual(r2["idan: MP attempts"], "8 ± 0")
        self.assertEqual(r1["gbfs-ff: d"], "n/a")
        self.assertEqual(r1["gbfs-ff: TP [s]"], "n/a")
        self.assertEqual(r1["gbfs-ff: MP [s]"], "1")
        self.assertEqual(r1["paper: d"], "2.33")
        modules = table_rows(section(md, "module times at 6 objects"), "Objects")["6"]
        self.assertEqual(modules["idan: motion executor [s]"], "not recorded")
        self.assertEqual(modules["paper: motion executor [s]"], "4.75 ± 2.02")

    def test_real_scenario_runs_have_their_own_table_and_stay_out_of_the_4_object_one(self):
        real = {"scene": "domains/clutter/scenes/real_baxter.json"}
        recs = [synthetic_record(objects=8, planner_options=real, depth=d, mp_attempts=10 * d)
                for d in (14, 16)] + [synthetic_record(objects=4, mp_time_s=0.5)]
        md = self.report(recs)
        real_row = table_rows(section(md, "real-Baxter scenario"), "Objects")["8"]
        self.assertEqual(real_row["idan: solved"], "2/2")
        self.assertEqual(real_row["idan: d (PDDL: plans)"], "15 ± 1.41")
        self.assertEqual(real_row["paper: d"], "15 ± 3")
        self.assertEqual(real_row["paper: MP attempts"], "130 ± 23")
        four = table_rows(section(md, "module times at 4 objects"), "Objects")
        self.assertEqual(list(four), ["4"])
        self.assertEqual(four["4"]["idan: motion planner [s]"], "0.5")
        csv_path = os.path.join(self.out, "paper_layouts_clutter_symbolic.csv")
        with open(csv_path, encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        d_rows = [r for r in rows if r["table"] == "real_scenario" and r["column"].startswith("d")]
        self.assertEqual([float(r["mean"]) for r in d_rows], [15.0])


TAMP_BINARY = os.environ.get("TAMP_BINARY", "")


@unittest.skipUnless(TAMP_BINARY and os.access(TAMP_BINARY, os.X_OK),
                     "set TAMP_BINARY to the tamp program (CTest does) to re-run and render runs")
class PicturesTest(RecordsFolderTest):
    """--pictures: one run per size traced again with the real tamp program and rendered; the
    report links what was written. The records are synthetic, but tamp re-runs their
    configuration (domain, world, objects, seed, limits) for real."""

    def records(self):
        recs = [synthetic_record(planner=planner, objects=objects, seed=seed,
                                 planner_options={"time_limit_s": "5", "candidates": "2"})
                for objects in (4, 8, 300) for seed in (2, 1) for planner in ("lama", "idan")]
        recs += [synthetic_record(domain="hanoi", planner="idan", objects=3, seed=1,
                                  planner_options={"policy": "lookahead", "depth_limit": "200"}),
                 synthetic_record(domain="multi_clutter", planner="idan", objects=12, seed=1,
                                  planner_options={"targets": "2", "time_limit_s": "5"})]
        return write_jsonl(os.path.join(self.dir, "records.jsonl"), recs)

    def test_a_rerun_repeats_every_option_that_changed_the_run(self):
        # A geometric clutter record at a non-default density, hand-over and limits: the
        # re-run asks for each (the scene of another density would be another problem), and
        # every option it passes is one `tamp run` takes.
        options = {"candidates": "3", "clutter_area": "0.011", "contacts": "steady",
                   "depth_limit": "50", "hand_over": "spot", "motion_planner": "RRTConnect",
                   "target_grasp": "relation", "time_limit_s": "30.000000",
                   "wall_time_limit_s": "290"}
        rec = synthetic_record(world="geometric", objects=16, seed=3, planner_options=options)
        args = tamp_report.rerun_arguments(rec)
        pairs = dict(zip(args[1::2], args[2::2]))
        expected = {"--clutter-area": "0.011", "--hand-over": "spot", "--contacts": "steady",
                    "--target-grasp": "relation", "--wall-time-limit": "290",
                    "--motion-planner": "rrtconnect", "--objects": "16", "--seed": "3"}
        self.assertEqual({flag: pairs.get(flag) for flag in expected}, expected)
        scene = tamp_report.rerun_arguments(
            synthetic_record(world="geometric", planner_options={"scene": "real_baxter.json"}))
        self.assertIn("real_baxter.json", scene[scene.index("--scene") + 1])
        usage = subprocess.run([TAMP_BINARY, "run", "--help"], capture_output=True,
                               text=True).stdout
        for flag in [a for a in args + scene if a.startswith("--")]:
            self.assertIn(flag + " ", usage, flag)

    def test_every_link_points_at_a_picture_of_that_size(self):
        res = run_script(self.records(), "--out", self.out, "--no-plots", "--pictures",
                         TAMP_BINARY)
        self.assertEqual(res.returncode, 0, res.stderr)
        report = read_text(os.path.join(self.out, "report.md"))
        section = report[report.index("## Pictures of one run per size"):]
        links = re.findall(r"\]\(([^)]+)\)", section)
        self.assertTrue(links)
        for link in links:
            self.assertTrue(os.path.isfile(os.path.join(self.out, link)), link)
        # Per size: the start and end pictures, the network (TMP-IDAN) and the replay page, of
        # the run with the lowest seed (seed 1), TMP-IDAN's rather than lama's.
        for tag, objects in (("clutter_symbolic", 4), ("clutter_symbolic", 8),
                             ("hanoi_symbolic", 3), ("multi_clutter_symbolic", 12)):
            folder = f"runs/{tag}/{objects}"
            for picture in ("start.png", "end.png", "replay.html"):
                self.assertIn(f"{folder}/{picture}", links)
            self.assertTrue(any(l.startswith(f"{folder}/network") for l in links), folder)
            with open(os.path.join(self.out, folder, "trace.json")) as f:
                trace = json.load(f)
            self.assertEqual((trace["planner"], trace["seed"], trace["objects"]),
                             ("idan", 1, objects))
            self.assertEqual(len(trace["steps"]), trace_record(self.out, folder)["executions"])
        self.assertIn("| 4 | idan, seed 1: solved in the sweep; traced again: solved |", section)
        # multi_clutter grows a network per robot and task: the first is linked.
        self.assertIn("runs/multi_clutter_symbolic/12/network_1.svg", links)
        # Above the size limit nothing is traced, and the table says so.
        self.assertIn("| 300 | idan, seed 1: solved in the sweep | not traced (too large) |", section)
        self.assertFalse(os.path.exists(os.path.join(self.out, "runs/clutter_symbolic/300")))

    def test_without_the_option_no_run_is_traced(self):
        res = run_script(self.records(), "--out", self.out, "--no-plots")
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertNotIn("## Pictures", read_text(os.path.join(self.out, "report.md")))
        self.assertFalse(os.path.exists(os.path.join(self.out, "runs")))


def trace_record(out, folder):
    with open(os.path.join(out, folder, "record.jsonl")) as f:
        return json.loads(f.readline())


class BadInputTest(RecordsFolderTest):
    def expect_error(self, text, expected):
        path = os.path.join(self.dir, "synthetic_bad.jsonl")
        with open(path, "w") as f:
            f.write(text)
        res = run_script(path, "--out", os.path.join(self.dir, "out"))
        self.assertEqual(res.returncode, 3, res.stderr)
        self.assertIn(expected.replace("FILE", path), res.stderr)
        self.assertEqual(len(res.stderr.strip().splitlines()), 1, res.stderr)

    def test_malformed_line_names_file_and_line(self):
        good = json.dumps(synthetic_record())
        self.expect_error(good + "\n" + good + "\n{not json\n", "FILE:3: expected one JSON object per line")

    def test_missing_field(self):
        rec = synthetic_record()
        del rec["tp_time_s"]
        self.expect_error(json.dumps(synthetic_record()) + "\n" + json.dumps(rec) + "\n",
                          "FILE:2: missing field 'tp_time_s' (expected number)")

    def test_wrong_type_and_status(self):
        self.expect_error(json.dumps(synthetic_record(depth="3")) + "\n",
                          "FILE:1: field 'depth' expected int, got \"3\"")
        self.expect_error(json.dumps(synthetic_record(status="done")) + "\n",
                          "FILE:1: field 'status' expected one of")

    def test_schema2_requires_its_fields(self):
        rec = synthetic_record()
        del rec["tp_core_s"]
        self.expect_error(json.dumps(rec) + "\n", "FILE:1: missing field 'tp_core_s' (expected number)")

    def test_empty_input(self):
        self.expect_error("\n", "FILE: no run records (empty input)")

    def test_deeply_nested_json(self):
        self.expect_error("[" * 100000 + "]" * 100000 + "\n", "FILE:1: expected one JSON object per line (nested too deeply)")

    def test_huge_integer(self):
        line = json.dumps(synthetic_record()).replace('"depth": 1', '"depth": 1' + "0" * 5000)
        self.expect_error(line + "\n", "FILE:1: expected one JSON object per line")

    def test_out_is_a_file_or_cannot_be_made(self):
        path = os.path.join(self.dir, "synthetic.jsonl")
        with open(path, "w") as f:
            f.write(json.dumps(synthetic_record()) + "\n")
        res = run_script(path, "--out", path, "--no-plots")
        self.assertEqual(res.returncode, 2, res.stderr)
        self.assertIn("exists and is not a directory", res.stderr)
        blocked = os.path.join(path, "below_a_file")  # a folder below a file cannot be made
        res = run_script(path, "--out", blocked, "--no-plots")
        self.assertEqual(res.returncode, 3, res.stderr)
        self.assertIn(f"{blocked}: cannot write", res.stderr)
        self.assertEqual(len(res.stderr.strip().splitlines()), 1, res.stderr)

    def test_missing_file(self):
        res = run_script(os.path.join(self.dir, "nope.jsonl"), "--out", self.dir)
        self.assertEqual(res.returncode, 3)
        self.assertIn("nope.jsonl: cannot read", res.stderr)


if __name__ == "__main__":
    unittest.main()
