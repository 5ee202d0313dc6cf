#!/usr/bin/env python3
"""Markdown table of a finished slope_house_study (docs/results.md): one row per content.

usage: study_table.py STUDY_DIR
Reads STUDY_DIR/summary.json (per-content peak statistics of the study driver) and the
runs' own summary.json files. Standard library only.
"""
import glob
import json
import os
import statistics
import sys


def main(study):
    per = json.load(open(os.path.join(study, "summary.json")))["per_content"]
    runs = {}
    for f in glob.glob(os.path.join(study, "runs", "c*_s*", "summary.json")):
        s = json.load(open(f))
        if "peak_impact_force_n" in s:
            runs.setdefault(round(s["rock_content_target"], 4), []).append(s)
    trend = json.load(open(os.path.join(study, "summary.json"))).get("spread_trend", {})
    spread = {round(c["content"], 4): c for c in trend.get("contents", [])}
    print("| content | runs | peak load: mean; median [min-max] | quartiles | spread (std) [95 % bootstrap] | "
          "peak of 0.2 s mean: median [min-max] | load from / to (median) | peak at (median) | runout (median) | "
          "house moved (median) | max speed (median; p99 soil) | escaped (max) | wall per run |")
    print("|" + "---|" * 13)
    for key in sorted(per, key=float):
        p, rs = per[key], runs.get(round(float(key), 4), [])
        if not rs:
            continue
        med = lambda k: statistics.median(r[k] for r in rs)
        kn = lambda v: "%.0f" % (v / 1e3)
        sp = spread.get(round(float(key), 4))
        spread_txt = "%s kN [%s-%s]" % (kn(sp["std_peak_n"]), kn(sp["std_peak_ci95_n"][0]),
                                        kn(sp["std_peak_ci95_n"][1])) if sp else "-"
        # The load's peak time (a run from before the load: the net force's).
        t_key = "peak_impact_load_time_s" if "peak_impact_load_time_s" in rs[0] else "peak_impact_time_s"
        print("| %.0f %% | %d | %s; %s kN [%s-%s] | %s-%s kN | %s | %s kN [%s-%s] | %.2f / %.2f s | %.2f s | %.1f m | "
              "%.2f m | %.1f m/s; %.1f m/s | %d | %.0f-%.0f s |" % (
                  100 * float(key), p["runs"], kn(p["mean_peak_n"]), kn(p["median_peak_n"]), kn(p["min_peak_n"]),
                  kn(p["max_peak_n"]), kn(p["q1_peak_n"]), kn(p["q3_peak_n"]), spread_txt, kn(p["median_peak_smoothed_n"]),
                  kn(p["min_peak_smoothed_n"]), kn(p["max_peak_smoothed_n"]), p["median_load_start_s"],
                  p["median_load_end_s"], med(t_key), med("runout_m"), med("house_displacement_m"),
                  med("max_speed_mps"), med("soil_speed_p99_max_mps"), max(r["escaped_particles"] for r in rs),
                  min(r["wall_s"] for r in rs), max(r["wall_s"] for r in rs)))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
