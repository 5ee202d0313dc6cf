#!/usr/bin/env python3
"""Compares two runs of a study driver (e.g. slope_house on TBB and on CUDA) key by key.

usage: compare_backends.py DIR_A DIR_B [--tol 1e-6]

Prints the scalar observables of both summary.json files with their relative
difference, and for impact_force.csv / time_series.csv the time up to which every
column agrees within --tol (relative to the column's largest magnitude so far) and
the largest relative difference over the whole series. Standard library only.
"""
import csv
import json
import os
import sys

KEYS = ["particles", "soil_particles", "dem_particles", "rocks", "rock_content_achieved", "settle_steps", "steps",
        "dem_substep_s", "peak_impact_force_n", "peak_impact_time_s", "runout_m", "max_speed_mps",
        "soil_speed_p99_max_mps", "house_displacement_m", "house_tilt_deg", "escaped_particles",
        "gate_house_peak_impact_force_n", "camp_peak_impact_force_n", "mixing_plant_peak_impact_force_n",
        "lost_particles", "backend", "device", "wall_s", "particle_steps_per_s"]


def rel(a, b):
    s = max(abs(a), abs(b))
    return 0.0 if s == 0 else abs(a - b) / s


def load_csv(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    tol = float(sys.argv[sys.argv.index("--tol") + 1]) if "--tol" in sys.argv else 1e-6
    if "--tol" in sys.argv:
        args.remove(sys.argv[sys.argv.index("--tol") + 1])
    a_dir, b_dir = args[:2]
    a = json.load(open(os.path.join(a_dir, "summary.json")))
    b = json.load(open(os.path.join(b_dir, "summary.json")))
    print("%-34s %22s %22s %10s" % ("key", a.get("backend", "A"), b.get("backend", "B"), "rel diff"))
    for k in KEYS:
        if k not in a and k not in b:
            continue
        va, vb = a.get(k), b.get(k)
        if isinstance(va, (int, float)) and isinstance(vb, (int, float)):
            print("%-34s %22.10g %22.10g %10.2e" % (k, va, vb, rel(va, vb)))
        else:
            print("%-34s %22s %22s" % (k, va, vb))
    for name in ["impact_force.csv", "time_series.csv"]:
        ra, rb = load_csv(os.path.join(a_dir, name)), load_csv(os.path.join(b_dir, name))
        n = min(len(ra), len(rb))
        if n == 0:
            continue
        cols = [c for c in ra[0] if c != "t" and c in rb[0]]
        scale = {c: 0.0 for c in cols}
        agree_until, diverged, worst = None, False, {c: 0.0 for c in cols}
        for i in range(n):
            ok = True
            for c in cols:
                scale[c] = max(scale[c], abs(ra[i][c]), abs(rb[i][c]))
                d = 0.0 if scale[c] == 0 else abs(ra[i][c] - rb[i][c]) / scale[c]
                worst[c] = max(worst[c], d)
                ok = ok and d <= tol
            diverged = diverged or not ok
            if not diverged:
                agree_until = ra[i]["t"]
        print("%s: %d / %d rows; all columns within %g up to t = %s s; largest relative difference per column:"
              % (name, n, max(len(ra), len(rb)), tol, agree_until))
        print("  " + ", ".join("%s %.2e" % (c, worst[c]) for c in cols))


if __name__ == "__main__":
    main()
