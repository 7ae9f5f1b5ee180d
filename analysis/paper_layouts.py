"""The paper's other result tables in their own layouts, our runs beside the paper's numbers.

Table 2 (clutter, per object count) lives in tamp_report.py; this module lays out the rest of
tables.json: `hanoi_av` (per disk count, motion planning per arm), `kitchen` (task planning by
module, motion planning per agent), the multi-robot Tables 1 and 2 (one per robot) and the
6-object module table, and clutter's 4-object module table and real-Baxter scenario.

Every cell of ours is mean ± sample sd over the solved runs of that size; `solved k/n` counts
every run. A figure a record does not carry (e.g. a per-arm split a world does not write) is `—`
and the table says it was not recorded, never filled in. The motion executor's time of the
paper's module tables is not a run-record field, so that column is always `not recorded`.
"""

import csv
import json
import os
import re
from collections import OrderedDict, defaultdict

from report_common import InputError, fmt_mean_sd, fmt_num, is_idan, markdown_table, mean_sd

NOT_RECORDED = "not recorded"
NOT_APPLICABLE = "n/a"  # a getter's answer where the figure has no meaning for that planner


def load_paper_tables(path):
    """All of tables.json (the layouts below take the keys they need)."""
    try:
        with open(path, encoding="utf-8") as f:
            tables = json.load(f)
        if not isinstance(tables, dict):
            raise ValueError("not a JSON object")
        return tables
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: expected the paper's tables.json ({e})")


# ---------------------------------------------------------------- reading one figure of a run

def field(name):
    return lambda rec: rec.get(name)


def agent_field(agent, name):
    """A per-agent figure (`agents`: kitchen, hanoi); None when the record has no such agent."""
    def get(rec):
        for entry in rec.get("agents") or []:
            if isinstance(entry, dict) and entry.get("agent") in (agent, f"{agent}_arm"):
                return entry.get(name)
        return None
    return get


def robot_field(index, name, joint_search_applies=True):
    """A per-robot figure (`robots`, multi_clutter), robot `index` in the record's order. A joint
    PDDL problem (allocation by search) plans for both robots at once: with
    joint_search_applies=False the figure does not apply to it."""
    def get(rec):
        if not joint_search_applies and (rec.get("allocation") or {}).get("method") == "search":
            return NOT_APPLICABLE
        robots = rec.get("robots")
        if isinstance(robots, list) and index < len(robots) and isinstance(robots[index], dict):
            return robots[index].get(name)
        return None
    return get


def planning_module(rec):
    """TMP-IDAN's AND/OR graph module; for a PDDL planner the matching part is its grounding."""
    return rec.get("tp_graph_s") if is_idan(rec["planner"]) else rec.get("tp_grounding_s")


def depth_or_plans(rec):
    return rec.get("depth") if is_idan(rec["planner"]) else rec.get("plans")


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def solved_cell(runs, get):
    """(cell text, (mean, sd) or None, lacking): mean ± sd of get over the solved runs; `lacking`
    when some solved run does not record the figure."""
    values = [get(r) for r in runs if r["status"] == "solved"]
    if values and all(v == NOT_APPLICABLE for v in values):
        return NOT_APPLICABLE, None, False
    if any(not is_number(v) for v in values):
        return NOT_RECORDED, None, True
    stat = mean_sd(values)
    return fmt_mean_sd(stat), stat, False


def paper_cell(value):
    """tables.json: [mean, sd] or a bare mean."""
    if isinstance(value, list) and len(value) == 2:
        return fmt_mean_sd((value[0], value[1]))
    return fmt_num(value) if is_number(value) else "—"


# ---------------------------------------------------------------- one layout

class Layout:
    """One of the paper's tables: rows by size, a column block per planner, then the paper's.
    `columns`: (header, getter over a record, paper column or None)."""

    single_size = None  # a paper table of one problem (no `rows`) is compared at this size

    def __init__(self, key, title, size_header, columns, note=""):
        self.key, self.title, self.size_header = key, title, size_header
        self.columns, self.note = columns, note

    def paper_rows(self, paper):
        """{size: {paper column: value}} from a table with `columns` and `rows`, or one row (a
        table of a single problem) placed at the size `single_size`."""
        table = (paper or {}).get(self.key)
        if not isinstance(table, dict):
            return {}, ""
        caption = table.get("caption", "")
        if "rows" in table:
            columns = table.get("columns", [])
            return {row[0]: dict(zip(columns, row)) for row in table["rows"] if row}, caption
        return {self.single_size: table}, caption

    def render(self, domain, world, series, paper):
        """(markdown, csv rows). `series`: {planner: [records]}, already filtered to this table."""
        by_planner = OrderedDict()
        for name, recs in series.items():
            sizes = defaultdict(list)
            for r in recs:
                sizes[r["objects"]].append(r)
            by_planner[name] = sizes
        paper_rows, caption = self.paper_rows(paper)
        sizes = sorted({s for p in by_planner.values() for s in p} | set(paper_rows))
        header = [self.size_header]
        for name in by_planner:
            header += [f"{name}: solved"] + [f"{name}: {h}" for h, _, _ in self.columns]
        paper_columns = [(h, p) for h, _, p in self.columns if p]
        if paper_rows:
            header += [f"paper: {re.sub(r' [(]PDDL: [^)]*[)]', '', h)}" for h, _ in paper_columns]
        rows, csv_rows, missing = [], [], set()
        for size in sizes:
            row = [size]
            for name, by_size in by_planner.items():
                runs = by_size.get(size)
                if not runs:
                    row += ["—"] * (1 + len(self.columns))
                    continue
                solved = sum(r["status"] == "solved" for r in runs)
                row.append(f"{solved}/{len(runs)}")
                for h, get, _ in self.columns:
                    cell, stat, lacking = solved_cell(runs, get)
                    if lacking:
                        missing.add(h)
                    row.append(cell)
                    mean, sd = stat or (None, None)
                    csv_rows.append([domain, world, self.key, name, size, h, len(runs), solved,
                                     "" if mean is None else repr(mean),
                                     "" if sd is None else repr(sd)])
            if paper_rows:
                p = paper_rows.get(size)
                row += [paper_cell(p.get(c)) if p else "—" for _, c in paper_columns]
            rows.append(row)
        text = [f"### {domain} / {world}: {self.title}", "",
                "`solved k/n` counts every run; the other cells are mean ± sample sd over the "
                "solved runs." + (f" {self.note}" if self.note else ""), "",
                markdown_table(header, rows)]
        if missing:
            text += ["", f"`{NOT_RECORDED}`: these runs' records do not carry "
                     f"{', '.join(sorted(missing))}."]
        if paper_rows:
            text += ["", f"`paper:` columns are the paper's ({caption}), copied from tables.json, "
                     "not measured here."]
        return "\n".join(text), csv_rows


class SingleProblemLayout(Layout):
    """A paper table of one problem (one row), compared at one size of ours."""

    def __init__(self, key, title, size_header, size, columns, note=""):
        super().__init__(key, title, size_header, columns, note)
        self.single_size = size


EXECUTOR = ("motion executor [s]", lambda rec: None, "motion_executor_s")

HANOI = Layout("hanoi_av", "the paper's Tower of Hanoi table (hanoi_av)", "Disks", [
    ("d (PDDL: plans)", depth_or_plans, "d"),
    ("moves", field("objects_rearranged"), None),
    ("TP [s]", field("tp_time_s"), "tp_s"),
    ("right MP [s]", agent_field("right", "mp_time_s"), "right_mp_s"),
    ("right MP attempts", agent_field("right", "mp_attempts"), "right_mp_attempts"),
    ("left MP [s]", agent_field("left", "mp_time_s"), "left_mp_s"),
    ("left MP attempts", agent_field("left", "mp_attempts"), "left_mp_attempts"),
], note="The optimal number of moves is 2^n - 1 (7, 15, 31, 63 for 3 to 6 disks); the paper's d "
        "counts graphs, which infeasible actions add to.")

KITCHEN = SingleProblemLayout("kitchen", "the paper's kitchen table", "Diners", 2, [
    ("d (PDDL: plans)", depth_or_plans, "d"),
    ("AND/OR graph (PDDL: grounding) [s]", planning_module, "and_or_graph_s"),
    ("graph-net (PDDL: state-space) search [s]", field("tp_search_s"), "graph_net_search_s"),
    ("MP right [s]", agent_field("right", "mp_time_s"), "mp_right_s"),
    ("MP left [s]", agent_field("left", "mp_time_s"), "mp_left_s"),
    ("MP base [s]", agent_field("base", "mp_time_s"), "mp_base_s"),
    ("attempts right", agent_field("right", "mp_attempts"), "mp_attempts_right"),
    ("attempts left", agent_field("left", "mp_attempts"), "mp_attempts_left"),
    ("attempts base", agent_field("base", "mp_attempts"), "mp_attempts_base"),
], note="The paper's problem has 2 diners; its row sits there.")


def multi_robot_layout(key, index):
    robot = f"R{index + 1}"
    return Layout(key, f"the paper's multi-robot table for {robot} ({key})", "Objects", [
        ("d", robot_field(index, "depth", joint_search_applies=False), "d"),
        ("TP [s]", robot_field(index, "tp_time_s", joint_search_applies=False), "tp_s"),
        ("MP [s]", robot_field(index, "mp_time_s"), "mp_s"),
        ("MP attempts", robot_field(index, "mp_attempts"), "mp_attempts"),
        ("objects re-arranged", robot_field(index, "objects_rearranged"), "objects_rearranged"),
    ], note=f"{robot} is the record's robot {index + 1} (`robots[{index}]`). A joint PDDL "
            "problem plans for both robots in one search: per-robot d and TP are `n/a` for it "
            "(its TP is the top-level figure, in the tables above).")


MODULE_COLUMNS = [
    ("AND/OR graph (PDDL: grounding) [s]", planning_module, "and_or_graph_s"),
    ("graph-net (PDDL: state-space) search [s]", field("tp_search_s"), "graph_net_search_s"),
    ("motion planner [s]", field("mp_time_s"), "motion_planner_s"),
]

MULTI_MODULES = SingleProblemLayout(
    "compana_multi_6_modules", "the paper's module times at 6 objects", "Objects", 6,
    MODULE_COLUMNS + [("MP attempts", field("mp_attempts"), "mp_attempts"), EXECUTOR])

CLUTTER_MODULES = SingleProblemLayout(
    "comp1_clutter_4_modules", "the paper's module times at 4 objects", "Objects", 4,
    MODULE_COLUMNS + [EXECUTOR])

REAL_SCENE = "real_baxter.json"
REAL_SCENARIO = SingleProblemLayout(
    "real_scenario", f"the paper's real-Baxter scenario (scene {REAL_SCENE})", "Objects", 8,
    [("d (PDDL: plans)", depth_or_plans, "d")] + MODULE_COLUMNS
    + [("MP attempts", field("mp_attempts"), "mp_attempts")],
    note="Only the runs of the scene file; 8 objects (seven cylinders and the white box).")


def is_real_scenario(rec):
    scene = (rec.get("planner_options") or {}).get("scene")
    return isinstance(scene, str) and os.path.basename(scene) == REAL_SCENE


def only(series, keep):
    out = OrderedDict((name, [r for r in recs if keep(r)]) for name, recs in series.items())
    return OrderedDict((name, recs) for name, recs in out.items() if recs)


def layouts_for(domain, series):
    """(layout, the series it reads) for a (domain, world) group."""
    if domain == "hanoi":
        return [(HANOI, series)]
    if domain == "kitchen":
        return [(KITCHEN, series)]
    if domain == "multi_clutter":
        return [(multi_robot_layout("table1_multi_R1", 0), series),
                (multi_robot_layout("table2_multi_R2", 1), series),
                (MULTI_MODULES, only(series, lambda r: r["objects"] == 6))]
    if domain == "clutter":
        generated = only(series, lambda r: not is_real_scenario(r))
        real = only(series, is_real_scenario)
        out = [(CLUTTER_MODULES, only(generated, lambda r: r["objects"] == 4))]
        return out + ([(REAL_SCENARIO, real)] if real else [])
    return []


def paper_layout_sections(domain, world, series, paper):
    """Markdown sections and long-form CSV rows of every layout this group has runs for."""
    sections, csv_rows = [], []
    for layout, recs in layouts_for(domain, series):
        if not recs:
            continue
        text, rows = layout.render(domain, world, recs, paper)
        sections.append(text)
        csv_rows += rows
    return sections, csv_rows


def write_paper_layouts_csv(path, csv_rows):
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["domain", "world", "table", "planner", "size", "column", "runs", "solved",
                    "mean", "sd"])
        w.writerows(csv_rows)
