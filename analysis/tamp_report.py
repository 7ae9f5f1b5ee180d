#!/usr/bin/python3
"""Turn TAMP run records (JSON Lines, docs/run_records.md) into the paper's tables and plots.

Reads one or more record files (shards are simply concatenated), validates every line against
schema version 2 (schema 1 records are read too, see normalize_record), and writes into --out:
  table_<domain>_<world>.md           a compact table (objects x planners: solved k/n and the
                                      median TP over all runs), the paper's Table 2 layout (one
                                      column block per planner) and the TP split by module
  table_<domain>_<world>.csv          the Table 2 numbers, one row per planner and size
  tp_split_<domain>_<world>.csv       the module split, one row per planner and size
  tp_vs_d_<domain>_<world>.png/.pdf   TP against network depth d, log-log, fitted slopes
  tp_vs_objects_<domain>_<world>.*    TP against the number of objects, log-log, fitted slopes
                                      (unsolved runs drawn as censored: "at least this long")
  search_vs_states_<domain>_<world>.* PDDL search time against registered states (n log n ref.)
  mp_vs_d_<domain>_<world>.*          MP attempts and executions against d (paper Fig. 6(b))
  paper_layouts_<domain>_<world>.csv  the paper's other tables (hanoi_av, kitchen, the multi-robot
                                      Tables 1 and 2, module tables, real scenario) in long form
  fits.json                           every fitted slope, its standard error, intercept, n,
                                      the method (solved-only OLS or censored Tobit) and the
                                      number of censored runs
  report.md                           all tables, the fits and the plain-language claims
  runs/<domain>_<world>/<objects>/    with --pictures TAMP: one run per size traced again and
                                      rendered (start/end pictures, network, replay page), linked
                                      from report.md
Exit codes: 0 success, 2 bad command line, 3 bad input (one line on stderr: file:line: what).
"""

import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
from collections import OrderedDict, defaultdict

from paper_layouts import load_paper_tables, paper_layout_sections, write_paper_layouts_csv
from report_common import (InputError, fmt_mean_sd, fmt_num, is_idan, markdown_table,
                           mean_sd)

EXIT_USAGE = 2
EXIT_BAD_INPUT = 3
SCHEMA_VERSIONS = (1, 2)

# Field -> expected type, in the order of docs/run_records.md. "int" excludes bool, and
# "number" accepts ints, because JSON writers print 0.0 as 0 and true is not a count.
SCHEMA = OrderedDict([
    ("schema", "int"), ("code_version", "string"), ("domain", "string"),
    ("planner", "string"), ("planner_options", "object"), ("world", "string"),
    ("objects", "int"), ("seed", "int"), ("failures", "bool"), ("status", "string"),
    ("depth", "int"), ("retry_graphs", "int"), ("tp_time_s", "number"),
    ("tp_graph_s", "number"), ("tp_search_s", "number"), ("tp_grounding_s", "number"),
    ("replans", "int"), ("mp_time_s", "number"), ("mp_attempts", "int"),
    ("executions", "int"), ("execution_failures", "int"), ("objects_rearranged", "int"),
    ("blocking_set_size", "int"), ("states_expanded", "int"), ("states_generated", "int"),
    ("peak_memory_mb", "number"), ("wall_time_s", "number"),
])
# Fields schema 2 added (docs/run_records.md): one accounting for both planners (TP = core + KB),
# PDDL's plans and states apart from TMP-IDAN's depth and hyper-arcs, and the error of a failed run.
SCHEMA2 = OrderedDict([
    ("tp_core_s", "number"), ("kb_time_s", "number"), ("plans", "int"),
    ("hyperarcs_evaluated", "int"), ("states_registered", "int"), ("reachable_states", "int"),
    ("error", "string"),
])
STATUSES = ("solved", "unsolvable", "no_feasible_transition", "depth_limit", "time_limit",
            "memory_limit", "internal_error")
# Older outputs spelt two statuses as `tamp plan --json` once did; they read as the same status.
STATUS_ALIASES = {"timeout": "time_limit", "memory-limit": "memory_limit"}

# The paper's Table 2 columns: (record field, header). For a PDDL planner the first column is its
# number of plans (`plans`), which is not a network depth.
TABLE2_COLUMNS = [("depth", "Avg. d"), ("tp_time_s", "TP [s]"), ("mp_time_s", "MP [s]"),
                  ("mp_attempts", "MP attempts"), ("objects_rearranged", "Objects to re-arrange")]
PDDL_DEPTH_COLUMN = ("plans", "Avg. plans")
# tables.json column name for each record field of TABLE2_COLUMNS.
PAPER_FIELD = {"depth": "d", "tp_time_s": "tp_s", "mp_time_s": "mp_s",
               "mp_attempts": "mp_attempts", "objects_rearranged": "objects_rearranged"}
PAPER_TABLE_KEY = "table0_clutter_single"




# ---------------------------------------------------------------- reading and validation

def type_ok(value, kind):
    if kind == "int":
        return isinstance(value, int) and not isinstance(value, bool)
    if kind == "number":
        return (isinstance(value, (int, float)) and not isinstance(value, bool)
                and math.isfinite(value))
    if kind == "bool":
        return isinstance(value, bool)
    if kind == "string":
        return isinstance(value, str)
    return isinstance(value, dict)


def validate_record(rec, where):
    """Raise InputError naming `where` (file:line) and the first thing that is wrong."""
    if not isinstance(rec, dict):
        raise InputError(f"{where}: expected a JSON object (one run record), got {type(rec).__name__}")
    for field, kind in SCHEMA.items():
        if field not in rec:
            raise InputError(f"{where}: missing field '{field}' (expected {kind})")
        if not type_ok(rec[field], kind):
            raise InputError(f"{where}: field '{field}' expected {kind}, got {json.dumps(rec[field])}")
    if rec["status"] in STATUS_ALIASES:
        rec["status"] = STATUS_ALIASES[rec["status"]]
    if rec["schema"] not in SCHEMA_VERSIONS:
        raise InputError(f"{where}: field 'schema' expected one of "
                         f"{', '.join(map(str, SCHEMA_VERSIONS))}, got {rec['schema']}")
    if rec["schema"] >= 2:
        for field, kind in SCHEMA2.items():
            if field not in rec:
                raise InputError(f"{where}: missing field '{field}' (expected {kind})")
            if not type_ok(rec[field], kind):
                raise InputError(f"{where}: field '{field}' expected {kind}, "
                                 f"got {json.dumps(rec[field])}")
    if rec["status"] not in STATUSES:
        raise InputError(f"{where}: field 'status' expected one of {', '.join(STATUSES)}, "
                         f"got {json.dumps(rec['status'])}")




def normalize_record(rec):
    """Schema 1 records in schema 2's terms, so old result files stay readable. Schema 1 had no
    core/KB split: its tp_time_s becomes tp_core_s and stays tp_time_s (for TMP-IDAN it excluded
    the knowledge base, which schema 1 kept in kb_time_s when present); PDDL's plans were in
    `depth`, TMP-IDAN's hyper-arcs in `states_expanded`; registered states were not recorded
    (None: no states fit). Marked `schema1` so the report can say which figures are old."""
    if rec["schema"] >= 2:
        return rec
    idan = is_idan(rec["planner"])
    rec = dict(rec)
    rec.update({
        "tp_core_s": rec["tp_time_s"], "kb_time_s": rec.get("kb_time_s", 0.0),
        "plans": 0 if idan else rec["depth"], "depth": rec["depth"] if idan else 0,
        "hyperarcs_evaluated": rec["states_expanded"] if idan else 0,
        "states_expanded": 0 if idan else rec["states_expanded"],
        "states_registered": None, "reachable_states": -1, "error": "", "schema1": True,
    })
    return rec


def read_records(paths):
    """All records of all files in order. Blank lines are skipped (a trailing newline is common)."""
    records = []
    for path in paths:
        try:
            with open(path, encoding="utf-8") as f:
                lines = f.readlines()
        except (OSError, UnicodeDecodeError) as e:
            raise InputError(f"{path}: cannot read: {e}")
        for number, line in enumerate(lines, start=1):
            if not line.strip():
                continue
            where = f"{path}:{number}"
            try:
                rec = json.loads(line)
            except json.JSONDecodeError as e:
                raise InputError(f"{where}: expected one JSON object per line ({e.msg}, column {e.colno})")
            except RecursionError:
                raise InputError(f"{where}: expected one JSON object per line (nested too deeply)")
            except ValueError as e:  # e.g. an integer of more digits than Python converts
                raise InputError(f"{where}: expected one JSON object per line ({str(e)[:80]})")
            validate_record(rec, where)
            records.append(normalize_record(rec))
    if not records:
        raise InputError(f"{', '.join(paths)}: no run records (empty input)")
    return records


def load_paper_table(path):
    """Paper Table 2 rows keyed by object count: {objects: {field: value}}."""
    try:
        with open(path, encoding="utf-8") as f:
            table = json.load(f)[PAPER_TABLE_KEY]
        columns = table["columns"]
        rows = {int(row[0]): dict(zip(columns, row)) for row in table["rows"]}
        return {"caption": table.get("caption", ""), "rows": rows}
    except (OSError, ValueError, KeyError, TypeError, IndexError) as e:
        raise InputError(f"{path}: expected the paper's tables.json with key '{PAPER_TABLE_KEY}' ({e})")


# ---------------------------------------------------------------- grouping and statistics

def file_tag(domain, world):
    """<domain>_<world> for file names; record strings are not trusted to be path-safe."""
    return re.sub(r"[^A-Za-z0-9_.-]", "_", f"{domain}_{world}")


def group_key(rec):
    return (rec["domain"], rec["world"])


# planner_options that make a different TMP-IDAN out of the same planner name: each value gets
# its own series (hanoi's move policies; the earlier software's reset), the default none.
SERIES_OPTIONS = (("policy", None), ("network_reset", "in-place"))
# A hanoi scene other than the standard one is another problem: a series of its own. (A clutter
# scene file is laid out by the paper layouts' real-scenario table instead.)
HANOI_DEFAULT_SCENE = "standard"


def series_label(rec, mixed_failures):
    """One table block / plot line per planner and SERIES_OPTIONS value, e.g. `idan (schedule)`;
    split by the failure model only if it varies, so runs with and without failures are never
    averaged together."""
    label = rec["planner"]
    options = rec.get("planner_options") or {}
    variant = [str(options[k]) for k, default in SERIES_OPTIONS
               if k in options and options[k] != default]
    if rec["domain"] == "hanoi" and options.get("scene", HANOI_DEFAULT_SCENE) != HANOI_DEFAULT_SCENE:
        variant.append(str(options["scene"]))
    if variant:
        label += f" ({', '.join(variant)})"
    if mixed_failures:
        return label + (" +failures" if rec["failures"] else " -failures")
    return label


def split_by_group(records):
    """{(domain, world): {series: [records]}} with series sorted idan first, then by name."""
    groups = defaultdict(list)
    for rec in records:
        groups[group_key(rec)].append(rec)
    result = OrderedDict()
    for key in sorted(groups):
        recs = groups[key]
        mixed = len({r["failures"] for r in recs}) > 1
        series = defaultdict(list)
        for rec in recs:
            series[series_label(rec, mixed)].append(rec)
        order = sorted(series, key=lambda s: (not s.startswith("idan"), s))
        result[key] = OrderedDict((s, series[s]) for s in order)
    return result


def consistency_warnings(groups):
    """Things that make averages questionable but are not errors: say them, don't hide them."""
    warnings = []
    versions = {r["code_version"] for g in groups.values() for rs in g.values() for r in rs}
    if len(versions) > 1:
        warnings.append(f"records come from {len(versions)} code versions: {', '.join(sorted(versions))}")
    for (domain, world), series in groups.items():
        for name, recs in series.items():
            options = {json.dumps(r["planner_options"], sort_keys=True) for r in recs}
            if len(options) > 1:
                warnings.append(f"{domain}/{world}/{name}: {len(options)} different planner_options "
                                "are averaged together")
            seen = defaultdict(int)
            for r in recs:
                seen[(r["objects"], r["seed"])] += 1
            dups = sum(1 for c in seen.values() if c > 1)
            if dups:
                warnings.append(f"{domain}/{world}/{name}: {dups} (objects, seed) pairs occur more "
                                "than once (shards concatenated twice?)")
    return warnings




def censored_median(runs, field):
    """Median of `field` over all runs, an unsolved run counting as "at least its value" (it ran
    that long without a plan; a time-limited run at least the limit). Returns (median, bound):
    bound is True when the median is only a lower bound, i.e. a censored run sits at or below the
    middle position and could move it if its true value were known. Censored runs sort after
    exact ones of the same value."""
    if not runs:
        return None, False
    order = sorted(runs, key=lambda r: (r[field], r["status"] != "solved"))
    n = len(order)
    middle = [n // 2] if n % 2 else [n // 2 - 1, n // 2]
    value = sum(order[i][field] for i in middle) / len(middle)
    bound = any(r["status"] != "solved" for r in order[:middle[-1] + 1])
    return value, bound


def summarize(recs, fields):
    """Per object count: runs, solved, unsolved statuses, mean/sd over the solved runs, and the
    median TP over all runs (censored runs as lower bounds). Means use solved runs only and are
    labelled so: an unsolved run's time measures a limit or a failure, not a plan."""
    by_size = defaultdict(list)
    for r in recs:
        by_size[r["objects"]].append(r)
    rows = OrderedDict()
    for objects in sorted(by_size):
        runs = by_size[objects]
        solved = [r for r in runs if r["status"] == "solved"]
        unsolved = defaultdict(int)
        for r in runs:
            if r["status"] != "solved":
                unsolved[r["status"]] += 1
        rows[objects] = {"runs": len(runs), "solved": len(solved), "unsolved": dict(unsolved),
                         "stats": {f: mean_sd([r[f] for r in solved]) for f in fields},
                         "tp_median": censored_median(runs, "tp_time_s")}
    return rows


# ---------------------------------------------------------------- fitting

def fit_power_law(xs, ys):
    """Least-squares line through (log10 x, log10 y): y = 10^intercept * x^slope.
    Points with x <= 0 or y <= 0 have no logarithm and are dropped and counted.
    slope_se is the usual OLS standard error sqrt(s^2 / Sxx) with s^2 = SSR / (n - 2);
    it needs n >= 3, and a slope needs at least two distinct x values."""
    pts = [(math.log10(x), math.log10(y)) for x, y in zip(xs, ys) if x > 0 and y > 0]
    fit = {"n_points": len(pts), "n_ignored_nonpositive": len(xs) - len(pts),
           "slope": None, "slope_se": None, "intercept": None, "note": ""}
    n = len(pts)
    if n < 2 or len({p[0] for p in pts}) < 2:
        fit["note"] = "not fitted: fewer than two distinct positive x values"
        return fit
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    slope = sxy / sxx
    intercept = my - slope * mx
    fit["slope"], fit["intercept"] = slope, intercept
    if n >= 3:
        ssr = sum((p[1] - intercept - slope * p[0]) ** 2 for p in pts)
        fit["slope_se"] = math.sqrt(ssr / (n - 2) / sxx)
    else:
        fit["note"] = "two points: slope has no uncertainty estimate"
    return fit


def nlogn_reference_slope(xs):
    """The slope a perfect y = x ln x (the paper's n log n) would show on a log-log fit over these x values (it is
    1 + about 1/ln x, so it depends on the range). None if fewer than two distinct x > 1."""
    pts = sorted({x for x in xs if x > 1})
    if len(pts) < 2:
        return None
    return fit_power_law(pts, [x * math.log(x) for x in pts])["slope"]


def _log_survival(z):
    """log(1 - Phi(z)) without underflow far in the tail (Mills-ratio asymptote)."""
    if z < 30.0:
        return math.log(0.5 * math.erfc(z / math.sqrt(2.0)))
    return -0.5 * z * z - math.log(z) - 0.5 * math.log(2.0 * math.pi)


def tobit_power_law(xs, ys, censored):
    """Censored (Tobit) regression of log10 y on log10 x: uncensored runs contribute the normal
    density of their residual, a censored run (unsolved: its true time is at least y) the
    probability that the line plus noise lies above y. Maximum likelihood over (intercept,
    slope, log sigma) by damped Newton steps; the slope's standard error from the inverse of the
    observed information (numerical Hessian). Without censored points this is the OLS fit."""
    import numpy as np
    keep = [(x, y, c) for x, y, c in zip(xs, ys, censored) if x > 0 and y > 0]
    n_cens = sum(1 for _, _, c in keep if c)
    if n_cens == 0:
        fit = fit_power_law(xs, ys)
        fit["method"] = "OLS (no censored runs)"
        return fit
    fit = {"n_points": len(keep), "n_ignored_nonpositive": len(xs) - len(keep),
           "slope": None, "slope_se": None, "intercept": None, "note": "", "method": "Tobit"}
    X = np.array([math.log10(x) for x, _, _ in keep])
    Y = np.array([math.log10(y) for _, y, _ in keep])
    C = np.array([c for _, _, c in keep], dtype=bool)
    if len({x for x, y, c in keep if not c}) < 2:
        fit["note"] = "not fitted: fewer than two distinct x values among the solved runs"
        return fit

    def nll(theta):
        a, b, log_s = theta
        sigma = math.exp(log_s)
        z = (Y - a - b * X) / sigma
        total = float(np.sum(0.5 * z[~C] ** 2 + log_s + 0.5 * math.log(2.0 * math.pi)))
        total -= sum(_log_survival(float(v)) for v in z[C])
        return total

    def grad_hess(theta, h=1e-5):
        k = len(theta)
        g = np.zeros(k)
        H = np.zeros((k, k))
        f0 = nll(theta)
        for i in range(k):
            e = np.zeros(k)
            e[i] = h
            g[i] = (nll(theta + e) - nll(theta - e)) / (2 * h)
            H[i, i] = (nll(theta + e) - 2 * f0 + nll(theta - e)) / h ** 2
            for j in range(i):
                d = np.zeros(k)
                d[j] = h
                H[i, j] = H[j, i] = (nll(theta + e + d) - nll(theta + e - d) - nll(theta - e + d)
                                     + nll(theta - e - d)) / (4 * h * h)
        return g, H

    b0, a0 = np.polyfit(X, Y, 1)
    resid = Y - a0 - b0 * X
    theta = np.array([a0, b0, math.log(max(float(np.std(resid)), 1e-3))])
    converged = False
    for _ in range(200):
        g, H = grad_hess(theta)
        try:
            step = np.linalg.solve(H, g)
        except np.linalg.LinAlgError:
            step = g
        if not np.all(np.isfinite(step)) or np.dot(step, g) <= 0:
            step = g  # not a descent direction: fall back to the gradient
        t, f0 = 1.0, nll(theta)
        while t > 1e-8 and nll(theta - t * step) > f0:
            t *= 0.5
        theta = theta - t * step
        if np.max(np.abs(t * step)) < 1e-9:
            converged = True
            break
    _, H = grad_hess(theta)
    if not converged or abs(theta[1]) > 20 or theta[2] < math.log(1e-6):
        fit["note"] = "not fitted: the censored fit has no finite maximum on these runs"
        return fit
    try:
        cov = np.linalg.inv(H)
    except np.linalg.LinAlgError:
        cov = None
    fit["intercept"], fit["slope"] = float(theta[0]), float(theta[1])
    if cov is not None and cov[1, 1] > 0:
        fit["slope_se"] = math.sqrt(float(cov[1, 1]))
    return fit


# What each planner's time is fitted against: (x field, x name, y field, method). TMP-IDAN's TP
# against its network depth, PDDL's search time against the states its search registered (the
# paper's n), both TP against objects. Against d and states only solved runs have an x that
# means something (an unsolved run's depth or state count is a lower bound of an unknown
# value), so those fits are solved-only and say how many runs they left out; against objects
# every run has its x, and unsolved runs enter as censored times (Tobit).
FIT_SPECS = {
    "idan": [("depth", "d", "tp_time_s", "solved"), ("objects", "objects", "tp_time_s", "tobit")],
    "pddl": [("states_registered", "states", "tp_search_s", "solved"),
             ("objects", "objects", "tp_time_s", "tobit")],
}


def fit_series(recs, xfield, yfield, method):
    """Fit over the individual runs (not the per-size means), so every seed counts."""
    usable = [r for r in recs if r.get(xfield) is not None]
    solved = [r for r in usable if r["status"] == "solved"]
    if method == "tobit":
        fit = tobit_power_law([r[xfield] for r in usable], [r[yfield] for r in usable],
                              [r["status"] != "solved" for r in usable])
        fit["n_censored"] = len(usable) - len(solved)
        fit["n_unsolved_excluded"] = 0
    else:
        fit = fit_power_law([r[xfield] for r in solved], [r[yfield] for r in solved])
        fit["method"] = "OLS over solved runs"
        fit["n_censored"] = 0
        fit["n_unsolved_excluded"] = len(usable) - len(solved)
    if len(usable) < len(recs):
        fit["note"] = (fit["note"] + "; " if fit["note"] else "") + \
            f"{len(recs) - len(usable)} runs do not record {xfield} (schema 1)"
    fit["x_values"] = [r[xfield] for r in solved if r[xfield] > 0 and r[yfield] > 0]
    return fit


def compute_fits(groups):
    fits = []
    for (domain, world), series in groups.items():
        for name, recs in series.items():
            for xfield, xname, yfield, method in FIT_SPECS["idan" if is_idan(name) else "pddl"]:
                fit = fit_series(recs, xfield, yfield, method)
                fit.update({"domain": domain, "world": world, "planner": name,
                            "x": xname, "y": yfield})
                fits.append(fit)
    return fits


PAPER_SERIES = "paper Table 2"


def compute_paper_fits(paper):
    """The same fit on the paper's Table 2, for comparison. The paper gives only per-size means
    (3 runs each), so this fits 8 means, not runs: its SE is not comparable one-to-one."""
    fits = []
    rows = paper["rows"].values()
    for xcol, xname in (("d", "d"), ("objects", "objects")):
        fit = fit_power_law([r[xcol] for r in rows], [r["tp_s"] for r in rows])
        fit.update({"domain": "clutter", "world": "paper", "planner": PAPER_SERIES, "x": xname,
                    "y": "tp_time_s", "n_unsolved_excluded": 0, "n_censored": 0,
                    "method": "OLS over the paper's means",
                    "x_values": [r[xcol] for r in rows if r[xcol] > 0 and r["tp_s"] > 0],
                    "note": "fitted to the paper's per-size means (3 runs each), not to runs"})
        fits.append(fit)
    return fits


# ---------------------------------------------------------------- claims

def claim_sentence(fit):
    """What the fitted exponent says, in words; only models within 2 SE are called consistent."""
    what = "TP" if fit["y"] == "tp_time_s" else "search time"
    who = f"{fit['planner']}, {what} vs {fit['x']}"
    if fit["slope"] is None:
        values = ", ".join(str(x) for x in sorted(set(fit["x_values"]))) or "none"
        return f"{who}: {fit['note']} (x values: {values}); no exponent can be fitted."
    s, se = fit["slope"], fit["slope_se"]
    if se is None:
        return f"{who}: slope {s:.2f} from two points only; no uncertainty, so no verdict."
    refs = [("constant", 0.0), ("linear", 1.0)]
    nlogn = nlogn_reference_slope(fit["x_values"])
    if nlogn is not None:
        refs.append((f"x log x (slope {nlogn:.2f} over this range of x)", nlogn))
    refs.append(("quadratic", 2.0))
    within = [name for name, ref in refs if abs(s - ref) <= 2 * se]
    unit = "per-size means" if fit["planner"] == PAPER_SERIES else "runs"
    text = f"{who}: slope {s:.2f} ± {se:.2f} (n = {fit['n_points']} {unit}"
    if fit["n_censored"]:
        text += f", {fit['n_censored']} of them unsolved and treated as censored (Tobit)"
    if fit["n_unsolved_excluded"]:
        text += f"; solved runs only, {fit['n_unsolved_excluded']} unsolved runs left out"
    text += ")"
    if within:
        text += "; consistent within 2 SE with " + " and with ".join(within)
        if len(within) > 1:
            text += " (the data cannot tell these apart)"
    else:
        text += "; not consistent within 2 SE with " + ", ".join(name.split(" (")[0] for name, _ in refs)
        text += " (decreasing)" if s < 0 else " (sublinear)" if s < 1 else " (superlinear)"
    if fit["n_ignored_nonpositive"]:
        text += f"; {fit['n_ignored_nonpositive']} runs with non-positive values ignored"
    if len(set(fit["x_values"])) < 4:
        text += f"; only {len(set(fit['x_values']))} distinct x values, so read with care"
    return text + "."


# ---------------------------------------------------------------- formatting







def table2_columns(name):
    """The Table 2 columns of one planner's block: PDDL shows its plans where TMP-IDAN shows d."""
    return ([PDDL_DEPTH_COLUMN] if not is_idan(name) else TABLE2_COLUMNS[:1]) + TABLE2_COLUMNS[1:]


def fmt_median(median):
    value, bound = median
    if value is None:
        return "—"
    return ("≥ " if bound else "") + fmt_num(value)


def fmt_seconds(v):
    """A time with its unit, as a person reads it: 6 µs, 1.7 ms, 328.0 ms, 3.02 s."""
    if v is None:
        return "—"
    if v < 1e-3:
        return f"{v * 1e6:.0f} µs"
    if v < 1.0:
        return f"{v * 1e3:.1f} ms"
    return f"{v:.2f} s"


def compact_markdown(domain, world, summaries):
    """Objects as rows, one cell per planner: `k/n, median TP` over all runs, `≥` when the median
    is only a lower bound (table2_markdown's summaries; the same numbers as its columns)."""
    sizes = sorted({o for s in summaries.values() for o in s})
    rows = []
    for objects in sizes:
        row = [objects]
        for summary in summaries.values():
            s = summary.get(objects)
            if s is None:
                row.append("—")
                continue
            value, bound = s["tp_median"]
            row.append(f"{s['solved']}/{s['runs']}, {'≥ ' if bound else ''}{fmt_seconds(value)}")
        rows.append(row)
    return "\n".join([f"### {domain} / {world}: solved runs and median TP over all runs", "",
                      "Each cell is `k/n` (runs solved out of runs started), then the median TP "
                      "(core + knowledge base) over all runs. `≥` marks a median that is only a "
                      "lower bound: unsolved runs count as at least the time they ran, and some "
                      "reach the middle of the sorted runs.", "",
                      markdown_table(["objects"] + list(summaries), rows)])


def table2_markdown(domain, world, series, paper):
    """Paper's Table 2 layout, one column block per planner side by side (plus the paper's)."""
    fields = [f for f, _ in TABLE2_COLUMNS] + [PDDL_DEPTH_COLUMN[0]]
    summaries = {name: summarize(recs, fields) for name, recs in series.items()}
    sizes = sorted({o for s in summaries.values() for o in s} | (set(paper["rows"]) if paper else set()))
    header = ["Objects"]
    for name in summaries:
        header += [f"{name}: solved"] + [f"{name}: {h}" for _, h in table2_columns(name)]
        header += [f"{name}: TP median, all runs"]
    if paper:
        header += [f"paper: {h}" for _, h in TABLE2_COLUMNS]
    rows = []
    for objects in sizes:
        row = [objects]
        for name, summary in summaries.items():
            s = summary.get(objects)
            columns = table2_columns(name)
            if s is None:
                row += ["—"] * (2 + len(columns))
            else:
                row += [f"{s['solved']}/{s['runs']}"]
                row += [fmt_mean_sd(s["stats"][f]) for f, _ in columns]
                row += [fmt_median(s["tp_median"])]
        if paper:
            p = paper["rows"].get(objects)
            row += [fmt_num(p[PAPER_FIELD[f]]) if p else "—" for f, _ in TABLE2_COLUMNS]
        rows.append(row)
    text = [f"### {domain} / {world}: Table 2 layout", "",
            "`solved k/n` counts every run started. The other columns are mean ± sample sd over "
            "the **solved runs only**; `TP median, all runs` counts every run, an unsolved one as "
            "at least the time it ran (`≥`: the median is only a lower bound because such runs "
            "reach the middle). TP = core + knowledge base for both planners (schema 2).", ""]
    text.append(markdown_table(header, rows))
    notes = unsolved_notes(summaries)
    if notes:
        text += ["", "Unsolved runs (counted in n and in the medians, not in the means): "
                 + "; ".join(notes) + "."]
    if paper:
        text += ["", f"`paper:` columns are the paper's Table 2 ({paper['caption']}; means only, "
                 "TMP-IDAN with MoveIt in CoppeliaSim simulation, with execution failures), copied from "
                 "tables.json, not measured here."]
    return "\n".join(text), summaries


def unsolved_notes(summaries):
    notes = []
    for name, summary in summaries.items():
        for objects, s in summary.items():
            for status, count in sorted(s["unsolved"].items()):
                notes.append(f"{name} at {objects} objects: {count}× {status}")
    return notes


def tp_split_rows(series):
    """TP = core + knowledge base, and the core by module: idan = AND/OR graph + graph-net
    search; PDDL = problem writing, parse and grounding + search."""
    fields = ["tp_time_s", "tp_core_s", "kb_time_s", "tp_graph_s", "tp_grounding_s", "tp_search_s",
              "mp_time_s"]
    rows = []
    for name, recs in series.items():
        idan = is_idan(name)
        for objects, s in summarize(recs, fields).items():
            st = s["stats"]
            rows.append({"planner": name, "objects": objects, "runs": s["runs"], "solved": s["solved"],
                         "tp": st["tp_time_s"], "core": st["tp_core_s"], "kb": st["kb_time_s"],
                         "and_or_graph": st["tp_graph_s"] if idan else None,
                         "grounding": None if idan else st["tp_grounding_s"],
                         "search": st["tp_search_s"], "mp": st["mp_time_s"]})
    return rows


def tp_split_markdown(domain, world, rows):
    header = ["Planner", "Objects", "solved", "TP [s]", "core [s]", "KB [s]", "AND/OR graph [s]",
              "grounding [s]", "search [s] (graph-net / state space)", "MP [s]"]
    body = [[r["planner"], r["objects"], f"{r['solved']}/{r['runs']}", fmt_mean_sd(r["tp"]),
             fmt_mean_sd(r["core"]), fmt_mean_sd(r["kb"]),
             fmt_mean_sd(r["and_or_graph"]) if r["and_or_graph"] else "—",
             fmt_mean_sd(r["grounding"]) if r["grounding"] else "—",
             fmt_mean_sd(r["search"]), fmt_mean_sd(r["mp"])] for r in rows]
    return "\n".join([f"### {domain} / {world}: task-planning time by part", "",
                      "Mean ± sd over the solved runs. TP = core + KB for both planners. Core: "
                      "TMP-IDAN's AND/OR graph module (NAG, Update) + graph-net search (GFTS, "
                      "FNOTS); PDDL's problem writing, parse and grounding + search, all replans. "
                      "KB: every knowledge-base query the planner's loop makes.",
                      "", markdown_table(header, body)])


# ---------------------------------------------------------------- writing files

def write_table2_csv(path, domain, world, summaries):
    """Long format (one row per planner and size) so other tools need no header parsing."""
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        head = ["domain", "world", "planner", "objects", "runs", "solved", "unsolved_statuses"]
        fields = [f for f, _ in TABLE2_COLUMNS] + [PDDL_DEPTH_COLUMN[0]]
        for field in fields:
            head += [f"{field}_mean", f"{field}_sd"]
        w.writerow(head + ["tp_time_s_median_all", "tp_time_s_median_is_lower_bound"])
        for name, summary in summaries.items():
            for objects, s in summary.items():
                unsolved = ";".join(f"{k}={v}" for k, v in sorted(s["unsolved"].items()))
                row = [domain, world, name, objects, s["runs"], s["solved"], unsolved]
                for field in fields:
                    row += ["" if v is None else repr(v) for v in s["stats"][field]]
                median, bound = s["tp_median"]
                w.writerow(row + [repr(median), "true" if bound else "false"])


def write_tp_split_csv(path, domain, world, rows):
    parts = ["tp", "core", "kb", "and_or_graph", "grounding", "search", "mp"]
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["domain", "world", "planner", "objects", "runs", "solved"]
                   + [f"{p}_{k}" for p in parts for k in ("mean", "sd")])
        for r in rows:
            vals = []
            for p in parts:
                vals += ["" if v is None else repr(v) for v in (r[p] or (None, None))]
            w.writerow([domain, world, r["planner"], r["objects"], r["runs"], r["solved"]] + vals)


def write_fits_json(path, fits):
    public = [{k: v for k, v in fit.items() if k != "x_values"} for fit in fits]
    for item in public:
        item["model"] = "log10(y) = intercept + slope * log10(x); method says how unsolved runs enter"
    with open(path, "w", encoding="utf-8") as f:
        json.dump({"fits": public}, f, indent=2)
        f.write("\n")


# ---------------------------------------------------------------- plots

def points_by_size(recs, xfield, yfield):
    """Per object count over the solved runs: mean x, sd x, mean y, sd y (error bars over seeds)."""
    out = []
    by_size = defaultdict(list)
    for r in recs:
        if r["status"] == "solved":
            by_size[r["objects"]].append(r)
    for objects in sorted(by_size):
        runs = by_size[objects]
        mx, sx = mean_sd([r[xfield] for r in runs])
        my, sy = mean_sd([r[yfield] for r in runs])
        out.append((mx, sx or 0.0, my, sy or 0.0))
    return out


def log_safe_err(means, sds):
    """Lower error bar capped below the mean so a log axis never sees a non-positive value."""
    return [[min(s, 0.999 * m) if m > 0 else 0.0 for m, s in zip(means, sds)], sds]


def fit_label(name, fit):
    if fit["slope"] is None:
        return f"{name}: no fit ({len(set(fit['x_values']))} x value(s))"
    se = "" if fit["slope_se"] is None else f" ± {fit['slope_se']:.2f}"
    ignored = f", {fit['n_ignored_nonpositive']} ≤0 ignored" if fit["n_ignored_nonpositive"] else ""
    censored = f", {fit['n_censored']} censored" if fit.get("n_censored") else ""
    return f"{name}: slope {fit['slope']:.2f}{se}{ignored}{censored}"


def plot_paper_points(ax, paper, xcol, fit):
    """The paper's Table 2 means as grey crosses with their own fitted line, for comparison."""
    pts = sorted((r[xcol], r["tp_s"]) for r in paper["rows"].values() if r[xcol] > 0 and r["tp_s"] > 0)
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "x", color="0.4")
    if fit["slope"] is not None:
        xs = [pts[0][0], pts[-1][0]]
        ax.plot(xs, [10 ** fit["intercept"] * x ** fit["slope"] for x in xs], ":", color="0.4",
                label=fit_label(PAPER_SERIES + " (means)", fit))


def plot_time(plt, series, fits_by_series, xfield, yfield, xlabel, ylabel, title, path_base,
              paper=None, nlogn_reference=False):
    """Runs as faint dots, per-size means of the solved runs with sd bars, the fitted line, and
    every unsolved run as an open triangle at the time it ran (a lower bound: censored)."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    if paper is not None:
        plot_paper_points(ax, paper, "d" if xfield == "depth" else "objects", fits_by_series[PAPER_SERIES])
    censored_labelled = False
    all_x = []
    for i, (name, recs) in enumerate(series.items()):
        color = f"C{i}"
        recs = [r for r in recs if r.get(xfield) is not None]
        solved = [r for r in recs if r["status"] == "solved" and r[xfield] > 0 and r[yfield] > 0]
        unsolved = [r for r in recs if r["status"] != "solved" and r[xfield] > 0 and r[yfield] > 0]
        all_x += [r[xfield] for r in solved]
        ax.plot([r[xfield] for r in solved], [r[yfield] for r in solved], ".", color=color, alpha=0.3)
        if unsolved:
            ax.plot([r[xfield] for r in unsolved], [r[yfield] for r in unsolved], "^", mfc="none",
                    color=color, label=None if censored_labelled else "unsolved run (time ≥ shown)")
            censored_labelled = True
        pts = [p for p in points_by_size(recs, xfield, yfield) if p[0] > 0 and p[2] > 0]
        if pts:
            mx, sx, my, sy = zip(*pts)
            ax.errorbar(mx, my, xerr=log_safe_err(mx, sx) if any(sx) else None,
                        yerr=log_safe_err(my, sy) if any(sy) else None, fmt="o",
                        color=color, capsize=3)
        fit = fits_by_series.get(name)
        if fit is not None and fit["slope"] is not None:
            xs = sorted(set(fit["x_values"]))
            ax.plot(xs, [10 ** fit["intercept"] * x ** fit["slope"] for x in xs], "-", color=color,
                    label=fit_label(name, fit))
        else:
            ax.plot([], [], "o", color=color, label=fit_label(name, fit) if fit else name)
    if nlogn_reference:
        xs = sorted({x for x in all_x if x > 1})
        if len(xs) >= 2:
            # n log n through the geometric mean of the solved points, only its shape matters.
            pts = [(r[xfield], r[yfield]) for recs in series.values() for r in recs
                   if r["status"] == "solved" and r.get(xfield) and r[xfield] > 1 and r[yfield] > 0]
            k = math.exp(sum(math.log(y / (x * math.log(x))) for x, y in pts) / len(pts))
            ax.plot(xs, [k * x * math.log(x) for x in xs], "--", color="0.5", label="n log n (reference)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    return save_figure(plt, fig, path_base)


def plot_mp_vs_d(plt, series, title, path_base):
    """The paper's Fig. 6(b): MP attempts and executions against the network depth d."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for i, (name, recs) in enumerate(series.items()):
        xfield = "depth" if is_idan(name) else "plans"
        for yfield, marker, what in (("mp_attempts", "o", "MP attempts"), ("executions", "s", "executions")):
            pts = points_by_size(recs, xfield, yfield)
            if not pts:
                continue
            mx, sx, my, sy = zip(*pts)
            # Markers only: mean d is not monotone in the object count, so lines would zigzag.
            ax.errorbar(mx, my, xerr=sx if any(sx) else None, yerr=sy if any(sy) else None, fmt=marker, mfc="none" if yfield == "executions" else None,
                        color=f"C{i}", capsize=3, label=f"{name}: {what}")
    ax.set_xlabel("network depth d (PDDL: plans)")
    ax.set_ylabel("count per run")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    return save_figure(plt, fig, path_base)


def save_figure(plt, fig, path_base):
    fig.tight_layout()
    paths = [path_base + ".png", path_base + ".pdf"]
    for p in paths:
        fig.savefig(p, dpi=120)
    plt.close(fig)
    return paths


def write_plots(out, groups, fits, paper):
    import matplotlib
    matplotlib.use("Agg")  # no display on build machines
    import matplotlib.pyplot as plt
    written = []
    for (domain, world), series in groups.items():
        tag = file_tag(domain, world)

        def fits_for(xname):
            return {f["planner"]: f for f in fits if f["x"] == xname and
                    (f["domain"], f["world"]) in ((domain, world), (domain, "paper"))}

        idan = OrderedDict((n, r) for n, r in series.items() if is_idan(n))
        pddl = OrderedDict((n, r) for n, r in series.items() if not is_idan(n))
        clutter_paper = paper if domain == "clutter" else None
        if idan:
            written += plot_time(plt, idan, fits_for("d"), "depth", "tp_time_s", "network depth d",
                                 "task-planning time TP [s]",
                                 f"{domain} / {world}: TMP-IDAN TP vs d (line: fit over solved runs)",
                                 os.path.join(out, f"tp_vs_d_{tag}"), clutter_paper)
        written += plot_time(plt, series, fits_for("objects"), "objects", "tp_time_s",
                             "number of objects", "task-planning time TP [s]",
                             f"{domain} / {world}: TP vs objects (line: censored fit, all runs)",
                             os.path.join(out, f"tp_vs_objects_{tag}"), clutter_paper)
        if pddl:
            written += plot_time(plt, pddl, fits_for("states"), "states_registered", "tp_search_s",
                                 "states registered by the search (all plans of a run)",
                                 "search time [s]",
                                 f"{domain} / {world}: PDDL search time vs states (solved runs)",
                                 os.path.join(out, f"search_vs_states_{tag}"), None, True)
        written += plot_mp_vs_d(plt, series, f"{domain} / {world}: MP attempts and executions vs d",
                                os.path.join(out, f"mp_vs_d_{tag}"))
    return written


# ---------------------------------------------------------------- pictures of one run per size

# Sizes above this are not traced by default: a trace lists every object after every step, so it
# grows with steps x objects (a 2048-object TMP-IDAN run writes about 90 MB and takes tens of
# seconds more than the run itself).
PICTURES_MAX_OBJECTS = 256
# `tamp run` exit codes of a run that ended without solving (apps/exit_codes.h): its trace is
# written all the same.
UNSOLVED_EXIT_CODES = (4, 5)


def picture_runs(series):
    """The run to show per size: TMP-IDAN's (else the first planner's) with the lowest seed."""
    name = next((n for n in series if is_idan(n)), next(iter(series)))
    chosen = {}
    for rec in series[name]:
        best = chosen.get(rec["objects"])
        if best is None or rec["seed"] < best["seed"]:
            chosen[rec["objects"]] = rec
    return [chosen[n] for n in sorted(chosen)]


def rerun_arguments(rec):
    """`tamp run` options that repeat the run of `rec` (same instance, seed and limits): every
    recorded option that changes the run (a record carries only those that apply to it; a scene
    file is named as the run named it, relative to where it ran)."""
    opts = rec.get("planner_options", {})
    args = ["run", "--domain", rec["domain"], "--world", rec["world"], "--planner", rec["planner"],
            "--objects", str(rec["objects"]), "--seed", str(rec["seed"])]
    for option, cli in (("time_limit_s", "--time-limit"), ("depth_limit", "--depth-limit"),
                        ("wall_time_limit_s", "--wall-time-limit"),
                        ("candidates", "--candidates"), ("policy", "--policy"),
                        ("targets", "--targets"), ("network_reset", "--network-reset"),
                        ("scene", "--scene"), ("clutter_area", "--clutter-area"),
                        ("hand_over", "--hand-over"), ("target_grasp", "--target-grasp"),
                        ("contacts", "--contacts")):
        if option in opts:
            args += [cli, str(opts[option])]
    if "motion_planner" in opts:
        args += ["--motion-planner", opts["motion_planner"].lower()]
    if rec["failures"]:
        args.append("--failures")
    return args


def write_run_pictures(tamp, out, groups, max_objects):
    """Traces and renders one run per size of every group into out/runs/; the markdown section
    linking them (only files that were written)."""
    lines = ["## Pictures of one run per size", "",
             f"Each size's run traced again (`tamp run --trace`, the same seed and limits) and "
             f"rendered (`tamp render`; docs/run_traces.md). Sizes above {max_objects} objects "
             f"are not traced (a trace grows with steps x objects)."]
    for (domain, world), series in groups.items():
        tag = file_tag(domain, world)
        rows = []
        for rec in picture_runs(series):
            what = f"{rec['planner']}, seed {rec['seed']}: {rec['status']} in the sweep"
            if rec["objects"] > max_objects:
                rows.append([rec["objects"], what, "not traced (too large)", "", "", ""])
                continue
            rel = f"runs/{tag}/{rec['objects']}"
            folder = os.path.join(out, rel)
            os.makedirs(folder, exist_ok=True)
            trace = os.path.join(folder, "trace.json")
            run = subprocess.run([tamp] + rerun_arguments(rec) +
                                 ["--out", os.path.join(folder, "record.jsonl"), "--trace", trace],
                                 capture_output=True, text=True)
            if run.returncode not in (0,) + UNSOLVED_EXIT_CODES or not os.path.exists(trace):
                last = (run.stderr.strip().splitlines() or ["no output"])[-1]
                rows.append([rec["objects"], what, f"not traced: {last}", "", "", ""])
                continue
            try:
                with open(os.path.join(folder, "record.jsonl"), encoding="utf-8") as f:
                    what += f"; traced again: {json.loads(f.readline())['status']}"
            except (OSError, ValueError, KeyError):
                what += "; traced again: no record"
            subprocess.run([tamp, "render", trace, "--out", folder,
                            "--html", os.path.join(folder, "replay.html")],
                           capture_output=True, text=True)
            cells = []
            for stem, label in (("start", "start"), ("end", "end"), ("network", "network"),
                                ("replay", "replay page")):
                found = next((f for f in (f"{stem}.png", f"{stem}.svg", f"{stem}.html",
                                          f"{stem}_1.svg") if os.path.exists(os.path.join(folder, f))),
                             None)
                cells.append(f"[{label}]({rel}/{found})" if found else "")
            rows.append([rec["objects"], what] + cells)
        lines += ["", f"### {domain} / {world}", "",
                  markdown_table(["objects", "run", "start", "end", "network", "replay"], rows)]
    return "\n".join(lines)


# ---------------------------------------------------------------- main

def parse_args(argv):
    p = argparse.ArgumentParser(
        formatter_class=argparse.RawDescriptionHelpFormatter, description=__doc__,
        epilog="Example: /usr/bin/python3 analysis/tamp_report.py results/compare.jsonl --out "
               "results/report --paper ../shared/paper/tables.json.  Exit codes: 0 ok, 2 bad "
               "command line, 3 bad input (file:line: what was expected).")
    p.add_argument("records", nargs="+", metavar="RECORDS.jsonl",
                   help="run record files; several files are read as concatenated shards")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (created if missing)")
    p.add_argument("--paper", metavar="TABLES_JSON",
                   help=f"the paper's tables.json: adds its Table 2 ('{PAPER_TABLE_KEY}') as a "
                        "labelled column block to the clutter tables, and its other tables "
                        "(hanoi_av, kitchen, multi-robot, module tables) beside ours")
    p.add_argument("--no-plots", action="store_true", help="skip the matplotlib plots")
    p.add_argument("--pictures", metavar="TAMP",
                   help="the tamp binary: trace one run per size again (TMP-IDAN's, lowest seed) "
                        "and render its pictures into OUT/runs/, linked from report.md")
    p.add_argument("--pictures-max-objects", type=int, default=PICTURES_MAX_OBJECTS, metavar="N",
                   help=f"with --pictures, trace sizes up to N objects (default "
                        f"{PICTURES_MAX_OBJECTS})")
    return p.parse_args(argv)


def build_report(args):
    records = read_records(args.records)
    paper = load_paper_table(args.paper) if args.paper else None
    paper_tables = load_paper_tables(args.paper) if args.paper else None
    groups = split_by_group(records)
    os.makedirs(args.out, exist_ok=True)
    fits = compute_fits(groups) + (compute_paper_fits(paper) if paper else [])
    sections = [f"# Run report\n\n{len(records)} runs from {', '.join(args.records)}."]
    warnings = consistency_warnings(groups)
    if warnings:
        sections.append("Warnings:\n" + "\n".join(f"- {w}" for w in warnings))
    for (domain, world), series in groups.items():
        tag = file_tag(domain, world)
        t2, summaries = table2_markdown(domain, world, series, paper if domain == "clutter" else None)
        compact = compact_markdown(domain, world, summaries)
        split_rows = tp_split_rows(series)
        split = tp_split_markdown(domain, world, split_rows)
        layouts, layout_rows = paper_layout_sections(domain, world, series, paper_tables)
        with open(os.path.join(args.out, f"table_{tag}.md"), "w", encoding="utf-8") as f:
            f.write("\n\n".join([compact, t2, split] + layouts) + "\n")
        if layout_rows:
            write_paper_layouts_csv(os.path.join(args.out, f"paper_layouts_{tag}.csv"), layout_rows)
        write_table2_csv(os.path.join(args.out, f"table_{tag}.csv"), domain, world, summaries)
        write_tp_split_csv(os.path.join(args.out, f"tp_split_{tag}.csv"), domain, world, split_rows)
        sections += [compact, t2, split] + layouts
    sections.append(fits_markdown(fits))
    write_fits_json(os.path.join(args.out, "fits.json"), fits)
    if not args.no_plots:
        plots = write_plots(args.out, groups, fits, paper)
        sections.append("## Plots\n\n" + "\n".join(f"![{os.path.basename(p)}]({os.path.basename(p)})"
                                                 for p in plots if p.endswith(".png")))
    if args.pictures:
        sections.append(write_run_pictures(args.pictures, args.out, groups,
                                           args.pictures_max_objects))
    report = "\n\n".join(sections) + "\n"
    with open(os.path.join(args.out, "report.md"), "w", encoding="utf-8") as f:
        f.write(report)
    return report, warnings


def fits_markdown(fits):
    header = ["domain/world", "planner", "y", "x", "method", "slope", "± SE", "intercept (log10)",
              "n", "censored", "unsolved left out", "ignored ≤0"]
    rows = [[f"{f['domain']}/{f['world']}", f["planner"], f["y"], f["x"], f["method"],
             fmt_num(f["slope"]), fmt_num(f["slope_se"]), fmt_num(f["intercept"]), f["n_points"],
             f["n_censored"], f["n_unsolved_excluded"], f["n_ignored_nonpositive"]] for f in fits]
    claims = [f"- {f['domain']}/{f['world']}: {claim_sentence(f)}" for f in fits]
    return "\n".join(["## Fits: log10 y = intercept + slope · log10 x", "",
                      "Over the individual runs. Against objects every run counts: unsolved runs "
                      "are censored at the time they ran (Tobit maximum likelihood; SE from the "
                      "observed information). Against d (TMP-IDAN) and registered states (PDDL "
                      "search time) only solved runs have a meaningful x: those fits are OLS over "
                      "solved runs and the table says how many unsolved runs they leave out. A "
                      "time exponent is only as good as the timer resolution and the range of x.",
                      "", markdown_table(header, rows), "", "## Claims", "",
                      "Each sentence states what the fitted exponent is consistent with (within two "
                      "standard errors); it is not a verdict on the paper.", ""] + claims)


def main(argv=None):
    args = parse_args(argv)
    if os.path.exists(args.out) and not os.path.isdir(args.out):
        print(f"tamp_report: --out {args.out}: exists and is not a directory", file=sys.stderr)
        return EXIT_USAGE
    try:
        report, warnings = build_report(args)
    except InputError as e:
        print(f"tamp_report: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as e:  # the output folder or a file in it cannot be made or written
        print(f"tamp_report: {e.filename or args.out}: cannot write ({e.strerror})", file=sys.stderr)
        return EXIT_BAD_INPUT
    for w in warnings:
        print(f"tamp_report: warning: {w}", file=sys.stderr)
    print(report, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
