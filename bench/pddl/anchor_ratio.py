"""Old (5dfc540, the anchor's binary) vs new tamp plan on the anchor's files, interleaved."""
import json, subprocess, sys, statistics, os
OLD = "/work/wt-old/build/apps/tamp"; NEW = "/work/main/build/apps/tamp"
R = "/tmp/ref"
rows = [  # dir, domain file, problem file, search, heuristic, extra
 ("hanoi_arms_6", "astar", "blind"), ("hanoi_arms_7", "astar", "blind"), ("hanoi_classic_10", "astar", "blind"),
 ("clutter_conditional_32", "astar", "blind"),
 ("hanoi_arms_6", "astar", "lmcut"), ("hanoi_arms_7", "astar", "lmcut"), ("hanoi_classic_10", "astar", "lmcut"),
 ("hanoi_classic_10", "astar", "ff"), ("clutter_conditional_32", "astar", "ff"), ("clutter_chain_32", "astar", "ff"),
 ("hanoi_classic_10", "gbfs", "ff"), ("clutter_chain_32", "gbfs", "ff"),
]
lama = ["clutter_counts_32", "clutter_counts_64", "clutter_chain_32", "clutter_chain_64", "clutter_conditional_64", "hanoi_arms_7", "hanoi_classic_10"]
reps = int(sys.argv[1]) if len(sys.argv) > 1 else 3
def files(d):
    fs = sorted(os.listdir(f"{R}/{d}")); dom = [f for f in fs if "domain" in f][0]; prob = [f for f in fs if "domain" not in f][0]
    return f"{R}/{d}/{dom}", f"{R}/{d}/{prob}"
def run(binary, d, search, heur):
    dom, prob = files(d)
    args = [binary, "plan", dom, prob, "--search", search, "--json", "--time-limit", "120"]
    if search != "lama": args += ["--heuristic", heur]
    out = subprocess.run(args, capture_output=True, text=True).stdout
    j = json.loads(out); return j["search_s"], j.get("expanded"), j.get("cost"), j.get("status")
out = []
for d, s, h in rows:
    t_old, t_new = [], []
    for _ in range(reps):
        a = run(OLD, d, s, h); b = run(NEW, d, s, h); t_old.append(a[0]); t_new.append(b[0])
    rec = dict(problem=d, search=s, heuristic=h, old_expanded=a[1], new_expanded=b[1], old_cost=a[2], new_cost=b[2],
               old_s=t_old, new_s=t_new, old_med=statistics.median(t_old), new_med=statistics.median(t_new))
    print(json.dumps(rec), flush=True); out.append(rec)
for d in lama:
    t = []
    for _ in range(reps):
        b = run(NEW, d, "lama", ""); t.append(b[0])
    rec = dict(problem=d, search="lama", new_expanded=b[1], new_cost=b[2], status=b[3], new_s=t, new_med=statistics.median(t))
    print(json.dumps(rec), flush=True)
