#!/usr/bin/env python3
"""Study 1 statistics over runs from several sources: finished run folders and a CSV of runs
whose folders are gone (examples/slope_house_study/paper_resolution_21_runs.csv).

usage: combine_study.py [--prior CSV] [--out DIR] RUNS_DIR...
A RUNS_DIR holds c<content>_s<seed>/summary.json (slope_house's). A folder run replaces a CSV
row of the same content and seed. Writes DIR/peaks.csv, DIR/summary.json (per content: mean,
sample standard deviation, median, quartiles, range; the spread's percentile bootstrap as
slope_house_study computes it: seeds resampled within each content, 4000 resamples, the
least-squares slope of the standard deviation against content) and, where matplotlib
imports, DIR/peak_force_boxplot.png (means marked), and with slope_house_study's own
plot_study.py DIR/peak_spread_trend.png and DIR/impact_force_histories.png (Fig. 9: the load
history of every folder run that kept its impact_force.csv; CSV rows have none, and the
panels say how many of each content's runs they draw). Prints the docs/results.md table.
The bootstrap's random numbers are Python's (seed 20260), not the C++ driver's, so its
interval bounds differ from slope_house_study's in the last digit or so on the same runs.
"""
import argparse
import csv
import glob
import json
import os
import random
import statistics
import sys

FIELDS = ["content", "seed", "rocks", "peak_impact_load_n", "peak_impact_load_time_s", "impact_load_last1s_n",
          "runout_m", "house_displacement_m", "peak_impact_load_soil_n", "peak_impact_load_rock_n", "dx", "time_end",
          "source", "dir"]


def quantile(v, q):
    """Linear interpolation between order statistics (slope_house_study's definition)."""
    s = sorted(v)
    if not s:
        return float("nan")
    x = q * (len(s) - 1)
    i = int(x)
    return s[i] if i + 1 >= len(s) else s[i] + (x - i) * (s[i + 1] - s[i])


def sample_sd(v):
    return statistics.stdev(v) if len(v) >= 2 else 0.0


def read_prior(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(line for line in f if not line.startswith("#")):
            row = {k: (float(r[k]) if r.get(k) not in (None, "") else None) for k in FIELDS if k in r and k != "dir"}
            row["seed"] = int(row["seed"])
            row["source"] = os.path.basename(path)
            rows[(round(row["content"], 4), row["seed"])] = row
    return rows


def read_runs(folder):
    rows = {}
    for f in sorted(glob.glob(os.path.join(folder, "c*_s*", "summary.json"))):
        s = json.load(open(f))
        if "peak_impact_load_n" not in s:
            continue  # stopped before the end
        if not s.get("gates", {}).get("passed", True):
            sys.exit("%s: the run broke a physical check (gates): %s" % (f, s["gates"]))
        c = round(s["rock_content_target"], 4)
        seed = int(s["inputs"].get("rocks.seed", 1))
        row = {k: s.get(k) for k in FIELDS}
        row.update(content=c, seed=seed, source=os.path.dirname(f), dx=s["inputs"]["resolution.dx"],
                   time_end=s["inputs"]["time.end"])
        row["dir"] = os.path.dirname(f)
        rows[(c, seed)] = row
    return rows


def bootstrap(per, resamples=4000):
    used = [(c, v) for c, v in sorted(per.items()) if len(v) >= 2]
    if len(used) < 2:
        return {"note": "fewer than two contents with two or more runs: no spread trend"}

    def slope(sd):
        cm = sum(c for c, _ in used) / len(used)
        sm = sum(sd) / len(sd)
        num = sum((c - cm) * (s - sm) for (c, _), s in zip(used, sd))
        den = sum((c - cm) ** 2 for c, _ in used)
        return num / den

    rng = random.Random(20260)
    sds = [[] for _ in used]
    slopes = []
    for _ in range(resamples):
        sd = []
        for k, (_, v) in enumerate(used):
            draw = [v[rng.randrange(len(v))] for _ in v]
            sd.append(sample_sd(draw))
            sds[k].append(sd[-1])
        slopes.append(slope(sd))
    sd0 = [sample_sd(v) for _, v in used]
    return {"resamples": resamples,
            "contents": [{"content": c, "runs": len(v), "std_peak_n": s,
                          "std_peak_ci95_n": [quantile(d, 0.025), quantile(d, 0.975)]}
                         for (c, v), s, d in zip(used, sd0, sds)],
            "slope_n_per_unit_content": slope(sd0),
            "slope_ci95_n_per_unit_content": [quantile(slopes, 0.025), quantile(slopes, 0.975)]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--prior", help="CSV of runs without folders")
    ap.add_argument("--out", default="out/combined_study")
    ap.add_argument("runs", nargs="*")
    a = ap.parse_args()
    rows = read_prior(a.prior) if a.prior else {}
    for folder in a.runs:
        rows.update(read_runs(folder))
    if not rows:
        sys.exit("no runs found")
    # One study: runs of another resolution or length do not mix in silently.
    for key in ("dx", "time_end"):
        seen = {}
        for r in rows.values():
            seen.setdefault(r.get(key), []).append(r["source"] + " c%.2f s%d" % (r["content"], r["seed"]))
        if len(seen) > 1:
            sys.exit("runs differ in %s: %s" % (key, "; ".join("%s: %s" % (v, ", ".join(w[:3])) for v, w in seen.items())))
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "peaks.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        for key in sorted(rows):
            w.writerow(rows[key])
    per = {}
    for (c, _), r in sorted(rows.items()):
        per.setdefault(c, []).append(r["peak_impact_load_n"])
    stats = {}
    for c, v in sorted(per.items()):
        rs = [r for (cc, _), r in rows.items() if cc == c]
        stats["%.2f" % c] = {
            "runs": len(v), "mean_peak_n": statistics.mean(v), "std_peak_n": sample_sd(v),
            "median_peak_n": quantile(v, 0.5), "q1_peak_n": quantile(v, 0.25), "q3_peak_n": quantile(v, 0.75),
            "min_peak_n": min(v), "max_peak_n": max(v),
            "seeds": sorted(r["seed"] for r in rs),
            "median_peak_time_s": quantile([r["peak_impact_load_time_s"] for r in rs], 0.5),
            "median_runout_m": quantile([r["runout_m"] for r in rs], 0.5),
            "median_house_displacement_m": quantile([r["house_displacement_m"] for r in rs], 0.5),
            "held_last1s_n": [min(r["impact_load_last1s_n"] for r in rs), max(r["impact_load_last1s_n"] for r in rs)]}
    trend = bootstrap(per)
    summary = {"per_content": stats, "spread_trend": trend, "runs": len(rows),
               "sources": sorted({r["source"] for r in rows.values()})}
    json.dump(summary, open(os.path.join(a.out, "summary.json"), "w"), indent=2)

    kn = lambda x: "%.0f" % (x / 1e3)
    spread = {round(c["content"], 4): c for c in trend.get("contents", [])}
    print("| content | runs | peak load: mean; median [min-max] | quartiles | spread (std) [95 % bootstrap] | "
          "peak at (median) | runout (median) | house moved (median) | held over the last second |")
    print("|" + "---|" * 9)
    for key, p in stats.items():
        sp = spread.get(round(float(key), 4))
        sp_txt = "%s kN [%s-%s]" % (kn(sp["std_peak_n"]), kn(sp["std_peak_ci95_n"][0]),
                                    kn(sp["std_peak_ci95_n"][1])) if sp else "-"
        print("| %.0f %% | %d | %s; %s kN [%s-%s] | %s-%s kN | %s | %.2f s | %.1f m | %.2f m | %s-%s kN |" % (
            100 * float(key), p["runs"], kn(p["mean_peak_n"]), kn(p["median_peak_n"]), kn(p["min_peak_n"]),
            kn(p["max_peak_n"]), kn(p["q1_peak_n"]), kn(p["q3_peak_n"]), sp_txt, p["median_peak_time_s"],
            p["median_runout_m"], p["median_house_displacement_m"], kn(p["held_last1s_n"][0]),
            kn(p["held_last1s_n"][1])))
    if "slope_n_per_unit_content" in trend:
        lo, hi = trend["slope_ci95_n_per_unit_content"]
        print("\nspread slope: %+.1f kN per 10 %% of content, 95 %% bootstrap [%+.1f, %+.1f] kN" % (
            trend["slope_n_per_unit_content"] / 1e4, lo / 1e4, hi / 1e4))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no box plot (the data is written)", file=sys.stderr)
        return
    keys = list(stats)
    data = [[v / 1e3 for v in per[round(float(k), 4)]] for k in keys]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.boxplot(data, showmeans=True, meanprops={"marker": "D", "markerfacecolor": "red", "markeredgecolor": "red"})
    for i, d in enumerate(data, start=1):
        ax.scatter([i] * len(d), d, s=10, color="k", alpha=0.5, zorder=3)
    ax.set_xticks(range(1, len(keys) + 1))
    ax.set_xticklabels(["%.0f %%\n(%d run%s)" % (100 * float(k), stats[k]["runs"], "" if stats[k]["runs"] == 1 else "s") for k in keys])
    ax.set_xlabel("rock content")
    ax.set_ylabel("peak load on the house [kN]")
    ax.set_title("Peak load per content (box: quartiles, red diamond: mean)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "peak_force_boxplot.png"), dpi=120)
    plt.close(fig)

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "slope_house_study"))
    import plot_study
    plot_study.spread_trend_figure(trend, a.out)
    plot_study.load_histories_figure(list(rows.values()), a.out, counts={c: len(v) for c, v in per.items()})


if __name__ == "__main__":
    main()
