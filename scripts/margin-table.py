#!/usr/bin/env python3
"""Clearance and warning-time table of one or more `lgmd-rig sweep` outputs.

    build/bin/lgmd-rig sweep hover-push-left hover-push-right --seeds 10 --out out/m
    scripts/margin-table.py out/m [out/other ...]

Reads every DIR/trials/*/verdict.json and prints, per scenario, a Markdown
row: trials passed, collisions, worst and median clearance (m), and the
warning time: from the first escape command the FC acted on to the closest
approach (min_clearance_t_s) or, when the vehicle touched something, to the
first contact. Trials without an acted escape have no warning time ("-").
With --per-seed it also prints one row per trial (seed, result, clearance,
warning time). With --min-clearance M it exits 1, naming each offender, when
a trial did not pass or kept less than M metres (CTest uses this).
"""
import json
import os
import statistics
import sys


def warning_time_s(v):
    acted = [e["t_s"] for e in v.get("escapes", []) if e.get("acted")]
    if not acted:
        return None
    end = v["collisions"][0]["t_s"] if v.get("collisions") else v.get("min_clearance_t_s")
    if end is None:
        return None
    return end - acted[0]


def fmt(x, digits=3):
    return "-" if x is None else f"{x:.{digits}f}"


def main(argv):
    per_seed = "--per-seed" in argv
    argv = [a for a in argv if a != "--per-seed"]
    min_clearance = None
    if "--min-clearance" in argv:
        i = argv.index("--min-clearance")
        try:
            min_clearance = float(argv[i + 1])
        except (IndexError, ValueError):
            print("margin-table: --min-clearance needs a number of metres", file=sys.stderr)
            return 2
        del argv[i:i + 2]
    dirs = argv
    if not dirs:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    rows = {}
    for d in dirs:
        trials = os.path.join(d, "trials")
        if not os.path.isdir(trials):
            print(f"margin-table: {d}: no trials/ folder (not a sweep output)", file=sys.stderr)
            return 1
        for t in sorted(os.listdir(trials)):
            path = os.path.join(trials, t, "verdict.json")
            try:
                with open(path) as f:
                    v = json.load(f)
            except (OSError, ValueError) as e:
                print(f"margin-table: {path}: {e}", file=sys.stderr)
                return 1
            rows.setdefault(v["scenario"], []).append((v.get("seed"), v, t))
    print("| scenario | passed | collided | worst clearance m | median clearance m | warning time s (min / median) |")
    print("|---|---|---|---|---|---|")
    for name in sorted(rows):
        vs = [v for _, v, _ in rows[name]]
        clear = [v["min_clearance_m"] for v in vs if v.get("min_clearance_m") is not None]
        warn = [w for w in (warning_time_s(v) for v in vs) if w is not None]
        passed = sum(v["result"] == "pass" for v in vs)
        collided = sum(bool(v.get("collisions")) for v in vs)
        print(f"| {name} | {passed}/{len(vs)} | {collided} | {fmt(min(clear) if clear else None)} | "
              f"{fmt(statistics.median(clear) if clear else None)} | "
              f"{fmt(min(warn) if warn else None, 2)} / {fmt(statistics.median(warn) if warn else None, 2)} |")
    if per_seed:
        print()
        print("| scenario | seed | result | clearance m | warning time s |")
        print("|---|---|---|---|---|")
        for name in sorted(rows):
            for seed, v, t in sorted(rows[name], key=lambda r: (r[0] is None, r[0])):
                print(f"| {name} | {seed if seed is not None else t} | {v['result']} | "
                      f"{fmt(v.get('min_clearance_m'))} | {fmt(warning_time_s(v), 2)} |")
    if min_clearance is not None:
        bad = [(name, seed, v) for name in sorted(rows) for seed, v, _ in rows[name]
               if v["result"] != "pass" or v.get("min_clearance_m") is None or v["min_clearance_m"] < min_clearance]
        for name, seed, v in bad:
            print(f"FAIL: {name} seed {seed}: {v['result']}, clearance {fmt(v.get('min_clearance_m'))} m "
                  f"(at least {min_clearance} m wanted)")
        if bad:
            return 1
        print(f"every trial passed with at least {min_clearance} m")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
