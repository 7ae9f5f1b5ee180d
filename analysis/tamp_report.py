#!/usr/bin/python3
"""Turn TAMP run records (JSON Lines, docs/run_records.md) into the paper's tables and plots.

Reads one or more record files (shards are simply concatenated), validates every line against
schema version 1, and writes into --out:
  table_<domain>_<world>.md           the paper's Table 2 layout (one column block per planner)
                                      and the task-planning time split by module
  table_<domain>_<world>.csv          the Table 2 numbers, one row per planner and size
  tp_split_<domain>_<world>.csv       the module split, one row per planner and size
  tp_vs_d_<domain>_<world>.png/.pdf   TP against network depth d, log-log, fitted slopes
  tp_vs_objects_<domain>_<world>.*    TP against the number of objects, log-log, fitted slopes
  mp_vs_d_<domain>_<world>.*          MP attempts and executions against d (paper Fig. 6(b))
  fits.json                           every fitted slope, its standard error, intercept, n
  report.md                           all tables, the fits and the plain-language claims
Exit codes: 0 success, 2 bad command line, 3 bad input (one line on stderr: file:line: what).
"""

import argparse
import csv
import json
import math
import os
import re
import sys
from collections import OrderedDict, defaultdict

EXIT_BAD_INPUT = 3
SCHEMA_VERSION = 1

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
STATUSES = ("solved", "unsolvable", "no_feasible_transition", "depth_limit", "time_limit",
            "memory_limit")
# Older outputs spelt two statuses as `tamp plan --json` once did; they read as the same status.
STATUS_ALIASES = {"timeout": "time_limit", "memory-limit": "memory_limit"}

# The paper's Table 2 columns: (record field, header).
TABLE2_COLUMNS = [("depth", "Avg. d"), ("tp_time_s", "TP [s]"), ("mp_time_s", "MP [s]"),
                  ("mp_attempts", "MP attempts"), ("objects_rearranged", "Objects to re-arrange")]
# tables.json column name for each record field of TABLE2_COLUMNS.
PAPER_FIELD = {"depth": "d", "tp_time_s": "tp_s", "mp_time_s": "mp_s",
               "mp_attempts": "mp_attempts", "objects_rearranged": "objects_rearranged"}
PAPER_TABLE_KEY = "table0_clutter_single"


class InputError(Exception):
    """Bad input; the message is the one line printed before exiting with code 3."""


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
    if rec["schema"] != SCHEMA_VERSION:
        raise InputError(f"{where}: field 'schema' expected {SCHEMA_VERSION}, got {rec['schema']}")
    if rec["status"] not in STATUSES:
        raise InputError(f"{where}: field 'status' expected one of {', '.join(STATUSES)}, "
                         f"got {json.dumps(rec['status'])}")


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
            validate_record(rec, where)
            records.append(rec)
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


def series_label(rec, mixed_failures):
    """One table block / plot line per planner; split by the failure model only if it varies,
    so runs with and without failures are never averaged together."""
    if mixed_failures:
        return rec["planner"] + (" +failures" if rec["failures"] else " -failures")
    return rec["planner"]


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


def mean_sd(values):
    """Mean and sample standard deviation (n-1); sd is None for fewer than two values."""
    if not values:
        return None, None
    m = sum(values) / len(values)
    if len(values) < 2:
        return m, None
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


def summarize(recs, fields):
    """Per object count: runs, solved, unsolved statuses, and mean/sd over the solved runs.
    Averages use solved runs only: an unsolved run's times measure a limit, not the planner."""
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
                         "stats": {f: mean_sd([r[f] for r in solved]) for f in fields}}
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


def fit_series(recs, xfield, yfield):
    """Fit over the individual solved runs (not the per-size means), so every seed counts."""
    solved = [r for r in recs if r["status"] == "solved"]
    fit = fit_power_law([r[xfield] for r in solved], [r[yfield] for r in solved])
    fit["n_unsolved_excluded"] = len(recs) - len(solved)
    fit["x_values"] = [r[xfield] for r in solved if r[xfield] > 0 and r[yfield] > 0]
    return fit


def compute_fits(groups):
    fits = []
    for (domain, world), series in groups.items():
        for name, recs in series.items():
            for xfield, xname in (("depth", "d"), ("objects", "objects")):
                fit = fit_series(recs, xfield, "tp_time_s")
                fit.update({"domain": domain, "world": world, "planner": name,
                            "x": xname, "y": "tp_time_s"})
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
                    "y": "tp_time_s", "n_unsolved_excluded": 0,
                    "x_values": [r[xcol] for r in rows if r[xcol] > 0 and r["tp_s"] > 0],
                    "note": "fitted to the paper's per-size means (3 runs each), not to runs"})
        fits.append(fit)
    return fits


# ---------------------------------------------------------------- claims

def claim_sentence(fit):
    """What the fitted exponent says, in words; only models within 2 SE are called consistent."""
    who = f"{fit['planner']}, TP vs {fit['x']}"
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
    text = f"{who}: slope {s:.2f} ± {se:.2f} (n = {fit['n_points']} {unit})"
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

def fmt_num(v):
    return "—" if v is None else f"{v:.3g}"


def fmt_mean_sd(stat):
    m, sd = stat
    if m is None:
        return "—"
    return fmt_num(m) if sd is None else f"{fmt_num(m)} ± {fmt_num(sd)}"


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def table2_markdown(domain, world, series, paper):
    """Paper's Table 2 layout, one column block per planner side by side (plus the paper's)."""
    fields = [f for f, _ in TABLE2_COLUMNS]
    summaries = {name: summarize(recs, fields) for name, recs in series.items()}
    sizes = sorted({o for s in summaries.values() for o in s} | (set(paper["rows"]) if paper else set()))
    header = ["Objects"]
    for name in summaries:
        header += [f"{name}: solved"] + [f"{name}: {h}" for _, h in TABLE2_COLUMNS]
    if paper:
        header += [f"paper: {h}" for _, h in TABLE2_COLUMNS]
    rows = []
    for objects in sizes:
        row = [objects]
        for summary in summaries.values():
            s = summary.get(objects)
            if s is None:
                row += ["—"] * (1 + len(fields))
            else:
                row += [f"{s['solved']}/{s['runs']}"] + [fmt_mean_sd(s["stats"][f]) for f in fields]
        if paper:
            p = paper["rows"].get(objects)
            row += [fmt_num(p[PAPER_FIELD[f]]) if p else "—" for f in fields]
        rows.append(row)
    text = [f"### {domain} / {world}: Table 2 layout",
            "", "Mean ± sample sd over the solved runs of each size; `solved k/n` counts all runs.", ""]
    text.append(markdown_table(header, rows))
    notes = unsolved_notes(summaries)
    if notes:
        text += ["", "Unsolved runs (counted in n, not in the averages): " + "; ".join(notes) + "."]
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
    """Module split of TP: idan = AND/OR graph + graph-net search; PDDL = grounding + search."""
    fields = ["tp_time_s", "tp_graph_s", "tp_grounding_s", "tp_search_s", "mp_time_s"]
    rows = []
    for name, recs in series.items():
        is_idan = name.startswith("idan")
        for objects, s in summarize(recs, fields).items():
            st = s["stats"]
            rows.append({"planner": name, "objects": objects, "runs": s["runs"], "solved": s["solved"],
                         "tp": st["tp_time_s"], "and_or_graph": st["tp_graph_s"] if is_idan else None,
                         "grounding": None if is_idan else st["tp_grounding_s"],
                         "search": st["tp_search_s"], "mp": st["mp_time_s"]})
    return rows


def tp_split_markdown(domain, world, rows):
    header = ["Planner", "Objects", "solved", "TP [s]", "AND/OR graph [s]", "grounding [s]",
              "search [s] (graph-net / state space)", "MP [s]"]
    body = [[r["planner"], r["objects"], f"{r['solved']}/{r['runs']}", fmt_mean_sd(r["tp"]),
             fmt_mean_sd(r["and_or_graph"]) if r["and_or_graph"] else "—",
             fmt_mean_sd(r["grounding"]) if r["grounding"] else "—",
             fmt_mean_sd(r["search"]), fmt_mean_sd(r["mp"])] for r in rows]
    return "\n".join([f"### {domain} / {world}: task-planning time by module", "",
                      "Mean ± sd over solved runs. TMP-IDAN: AND/OR graph module (NAG, Update) + "
                      "graph-net search (GFTS, FNOTS); PDDL: parse + grounding + search, all replans.",
                      "", markdown_table(header, body)])


# ---------------------------------------------------------------- writing files

def write_table2_csv(path, domain, world, summaries):
    """Long format (one row per planner and size) so other tools need no header parsing."""
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        head = ["domain", "world", "planner", "objects", "runs", "solved", "unsolved_statuses"]
        for field, _ in TABLE2_COLUMNS:
            head += [f"{field}_mean", f"{field}_sd"]
        w.writerow(head)
        for name, summary in summaries.items():
            for objects, s in summary.items():
                unsolved = ";".join(f"{k}={v}" for k, v in sorted(s["unsolved"].items()))
                row = [domain, world, name, objects, s["runs"], s["solved"], unsolved]
                for field, _ in TABLE2_COLUMNS:
                    row += ["" if v is None else repr(v) for v in s["stats"][field]]
                w.writerow(row)


def write_tp_split_csv(path, domain, world, rows):
    parts = ["tp", "and_or_graph", "grounding", "search", "mp"]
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
        item["model"] = "log10(y) = intercept + slope * log10(x), least squares over solved runs"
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
    return f"{name}: slope {fit['slope']:.2f}{se}{ignored}"


def plot_paper_points(ax, paper, xcol, fit):
    """The paper's Table 2 means as grey crosses with their own fitted line, for comparison."""
    pts = sorted((r[xcol], r["tp_s"]) for r in paper["rows"].values() if r[xcol] > 0 and r["tp_s"] > 0)
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "x", color="0.4")
    if fit["slope"] is not None:
        xs = [pts[0][0], pts[-1][0]]
        ax.plot(xs, [10 ** fit["intercept"] * x ** fit["slope"] for x in xs], ":", color="0.4",
                label=fit_label(PAPER_SERIES + " (means)", fit))


def plot_tp(plt, series, fits_by_series, xfield, xlabel, title, path_base, paper=None):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    if paper is not None:
        plot_paper_points(ax, paper, "d" if xfield == "depth" else "objects", fits_by_series[PAPER_SERIES])
    for i, (name, recs) in enumerate(series.items()):
        color = f"C{i}"
        solved = [r for r in recs if r["status"] == "solved" and r[xfield] > 0 and r["tp_time_s"] > 0]
        ax.plot([r[xfield] for r in solved], [r["tp_time_s"] for r in solved], ".", color=color, alpha=0.3)
        pts = [p for p in points_by_size(recs, xfield, "tp_time_s") if p[0] > 0 and p[2] > 0]
        if pts:
            mx, sx, my, sy = zip(*pts)
            ax.errorbar(mx, my, xerr=log_safe_err(mx, sx) if any(sx) else None,
                        yerr=log_safe_err(my, sy) if any(sy) else None, fmt="o",
                        color=color, capsize=3)
        fit = fits_by_series[name]
        if fit["slope"] is not None:
            xs = sorted(set(fit["x_values"]))
            ax.plot(xs, [10 ** fit["intercept"] * x ** fit["slope"] for x in xs], "-", color=color,
                    label=fit_label(name, fit))
        else:
            ax.plot([], [], "o", color=color, label=fit_label(name, fit))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("task-planning time TP [s]")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    return save_figure(plt, fig, path_base)


def plot_mp_vs_d(plt, series, title, path_base):
    """The paper's Fig. 6(b): MP attempts and executions against the network depth d."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for i, (name, recs) in enumerate(series.items()):
        for yfield, marker, what in (("mp_attempts", "o", "MP attempts"), ("executions", "s", "executions")):
            pts = points_by_size(recs, "depth", yfield)
            if not pts:
                continue
            mx, sx, my, sy = zip(*pts)
            # Markers only: mean d is not monotone in the object count, so lines would zigzag.
            ax.errorbar(mx, my, xerr=sx if any(sx) else None, yerr=sy if any(sy) else None, fmt=marker, mfc="none" if yfield == "executions" else None,
                        color=f"C{i}", capsize=3, label=f"{name}: {what}")
    ax.set_xlabel("network depth d (PDDL: number of plans)")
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
        for xfield, xname, xlabel in (("depth", "d", "network depth d (PDDL: number of plans)"),
                                      ("objects", "objects", "number of objects")):
            by_series = {f["planner"]: f for f in fits if f["x"] == xname and
                         (f["domain"], f["world"]) in ((domain, world), (domain, "paper"))}
            written += plot_tp(plt, series, by_series, xfield, xlabel,
                               f"{domain} / {world}: TP vs {xname} (solved runs; line: log-log fit)",
                               os.path.join(out, f"tp_vs_{xname}_{tag}"),
                               paper if domain == "clutter" else None)
        written += plot_mp_vs_d(plt, series, f"{domain} / {world}: MP attempts and executions vs d",
                                os.path.join(out, f"mp_vs_d_{tag}"))
    return written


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
                        "labelled column block to the clutter tables")
    p.add_argument("--no-plots", action="store_true", help="skip the matplotlib plots")
    return p.parse_args(argv)


def build_report(args):
    records = read_records(args.records)
    paper = load_paper_table(args.paper) if args.paper else None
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
        split_rows = tp_split_rows(series)
        split = tp_split_markdown(domain, world, split_rows)
        with open(os.path.join(args.out, f"table_{tag}.md"), "w", encoding="utf-8") as f:
            f.write(t2 + "\n\n" + split + "\n")
        write_table2_csv(os.path.join(args.out, f"table_{tag}.csv"), domain, world, summaries)
        write_tp_split_csv(os.path.join(args.out, f"tp_split_{tag}.csv"), domain, world, split_rows)
        sections += [t2, split]
    sections.append(fits_markdown(fits))
    write_fits_json(os.path.join(args.out, "fits.json"), fits)
    if not args.no_plots:
        plots = write_plots(args.out, groups, fits, paper)
        sections.append("## Plots\n\n" + "\n".join(f"![{os.path.basename(p)}]({os.path.basename(p)})"
                                                 for p in plots if p.endswith(".png")))
    report = "\n\n".join(sections) + "\n"
    with open(os.path.join(args.out, "report.md"), "w", encoding="utf-8") as f:
        f.write(report)
    return report, warnings


def fits_markdown(fits):
    header = ["domain/world", "planner", "x", "slope", "± SE", "intercept (log10)", "n", "ignored ≤0",
              "unsolved excluded"]
    rows = [[f"{f['domain']}/{f['world']}", f["planner"], f["x"], fmt_num(f["slope"]),
             fmt_num(f["slope_se"]), fmt_num(f["intercept"]), f["n_points"],
             f["n_ignored_nonpositive"], f["n_unsolved_excluded"]] for f in fits]
    claims = [f"- {f['domain']}/{f['world']}: {claim_sentence(f)}" for f in fits]
    return "\n".join(["## Fits: log10 TP = intercept + slope · log10 x", "",
                      "Least squares over the individual solved runs; SE is the OLS standard error "
                      "of the slope. A time exponent is only as good as the timer resolution and "
                      "the range of x.", "", markdown_table(header, rows), "", "## Claims", "",
                      "Each sentence states what the fitted exponent is consistent with (within two "
                      "standard errors); it is not a verdict on the paper.", ""] + claims)


def main(argv=None):
    args = parse_args(argv)
    try:
        report, warnings = build_report(args)
    except InputError as e:
        print(f"tamp_report: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    for w in warnings:
        print(f"tamp_report: warning: {w}", file=sys.stderr)
    print(report, end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
