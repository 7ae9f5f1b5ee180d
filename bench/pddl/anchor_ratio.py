#!/usr/bin/env python3
"""Two `tamp` binaries, run by run interleaved, on the Fast Downward anchor's problem files.

Writes one JSON line per (problem, configuration): both binaries' expansions, costs and
search times. The anchor (../shared/anchors/fast-downward.md) measured Fast Downward beside the
binary at 5dfc540; with that binary as --old, the ratio to FD is (new / old) x (old / FD).

  anchor_ratio.py --old OLD/tamp --new build/apps/tamp --problems DIR [--reps 5] > out.jsonl

DIR holds one folder per problem (hanoi_arms_6, ...), each with the domain and problem files
written by the old binary's `tamp pddl-write DOMAIN --encoding E --size N --seed 1`.

`lama` has no counterpart in the old binary. Each `lama` run is therefore put between runs of
the old binary on two h_FF searches whose times the anchor measured beside FD (CALIBRATORS):
their time here over their time in the anchor's session is how fast the machine is at that
moment, so FD's lama-first time scaled by it is what FD would take here. `x_fd` of one run is
the new binary's expansions per second over FD's so scaled (the issue's measure: expansions
differ a little between the planners).
"""
import argparse
import json
import math
import os
import statistics
import subprocess

PAIRED = [("hanoi_arms_6", "astar", "blind"), ("hanoi_arms_7", "astar", "blind"),
          ("hanoi_classic_10", "astar", "blind"), ("clutter_conditional_32", "astar", "blind"),
          ("hanoi_arms_6", "astar", "lmcut"), ("hanoi_arms_7", "astar", "lmcut"),
          ("hanoi_classic_10", "astar", "lmcut"), ("hanoi_classic_10", "astar", "ff"),
          ("clutter_conditional_32", "astar", "ff"), ("clutter_chain_32", "astar", "ff"),
          ("hanoi_classic_10", "gbfs", "ff"), ("clutter_chain_32", "gbfs", "ff")]
# (problem, search, heuristic, the old binary's search seconds in the anchor's session)
CALIBRATORS = [("clutter_conditional_32", "astar", "ff", 0.024),
               ("hanoi_classic_10", "gbfs", "ff", 0.130)]
# FD lama-first in the anchor: (expanded, search seconds); None: at its timer's resolution, or
# not run
FD_LAMA = {"clutter_counts_32": None, "clutter_counts_64": (594, 0.056), "clutter_chain_32": None,
           "clutter_chain_64": (204, 0.020), "clutter_conditional_64": (64, 0.016),
           "hanoi_arms_7": (5286, 0.064), "hanoi_classic_10": (11892, 0.159)}
LAMA = ["clutter_counts_32", "clutter_counts_64", "clutter_chain_32", "clutter_chain_64",
        "clutter_conditional_64", "hanoi_arms_7", "hanoi_classic_10"]


def files(root, problem):
    names = sorted(os.listdir(os.path.join(root, problem)))
    domain = next(n for n in names if "domain" in n)
    task = next(n for n in names if "domain" not in n)
    return os.path.join(root, problem, domain), os.path.join(root, problem, task)


def run(binary, root, problem, search, heuristic):
    domain, task = files(root, problem)
    args = [binary, "plan", domain, task, "--search", search, "--json", "--time-limit", "120"]
    if search != "lama":
        args += ["--heuristic", heuristic]
    j = json.loads(subprocess.run(args, capture_output=True, text=True, check=False).stdout)
    return j["search_s"], j.get("expanded"), j.get("cost"), j.get("status")


def machineSpeed(old, root):
    """This moment's time over the anchor session's, geometric mean over CALIBRATORS."""
    log_sum = 0.0
    for problem, search, heuristic, anchor_s in CALIBRATORS:
        log_sum += math.log(run(old, root, problem, search, heuristic)[0] / anchor_s)
    return math.exp(log_sum / len(CALIBRATORS))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--old", required=True)
    p.add_argument("--new", required=True)
    p.add_argument("--problems", required=True)
    p.add_argument("--reps", type=int, default=5)
    p.add_argument("--lama-only", action="store_true", help="skip the paired A*/GBFS rows")
    a = p.parse_args()
    for problem, search, heuristic in [] if a.lama_only else PAIRED:
        old_s, new_s = [], []
        for _ in range(a.reps):
            o = run(a.old, a.problems, problem, search, heuristic)
            n = run(a.new, a.problems, problem, search, heuristic)
            old_s.append(o[0])
            new_s.append(n[0])
        print(json.dumps(dict(problem=problem, search=search, heuristic=heuristic,
                              old_expanded=o[1], new_expanded=n[1], old_cost=o[2], new_cost=n[2],
                              old_s=old_s, new_s=new_s, old_med=statistics.median(old_s),
                              new_med=statistics.median(new_s))), flush=True)
    for problem in LAMA:
        times, speeds, x_fd = [], [], []
        for _ in range(a.reps):
            before = machineSpeed(a.old, a.problems)
            n = run(a.new, a.problems, problem, "lama", "")
            speed = math.sqrt(before * machineSpeed(a.old, a.problems))
            times.append(n[0])
            speeds.append(speed)
            if FD_LAMA[problem] is not None:
                fd_expanded, fd_s = FD_LAMA[problem]
                x_fd.append((n[1] / n[0]) / (fd_expanded / (fd_s * speed)))
        print(json.dumps(dict(problem=problem, search="lama", new_expanded=n[1], new_cost=n[2],
                              status=n[3], new_s=times, new_med=statistics.median(times),
                              machine_time_factor=speeds, x_fd=x_fd,
                              x_fd_med=statistics.median(x_fd) if x_fd else None)),
              flush=True)


if __name__ == "__main__":
    main()
