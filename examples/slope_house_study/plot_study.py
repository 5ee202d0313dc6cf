"""Figures of a slope_house study: Fig. 9 (load histories), Fig. 10 (peak box plot) and the
spread's trend. Run on a study folder (peaks.csv, summary.json); scripts/combine_study.py
imports the history and trend figures for runs gathered from several sources."""
import csv, json, sys, os
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def load_histories_figure(runs, out, counts=None):
    """Fig. 9: per content, the load history of each run whose folder ("dir") kept its
    impact_force.csv, the rock contacts' part dotted where a rock touched the house.
    `counts`: runs per content, where some have no history (the title says how many are drawn)."""
    contents = sorted({float(r["content"]) for r in runs})
    if not contents:
        return
    fig, axes = plt.subplots(1, len(contents), figsize=(4 * len(contents), 3.4), sharey=True, squeeze=False)
    for ax, c in zip(axes[0], contents):
        drawn = 0
        for r in runs:
            if float(r["content"]) != c or not r.get("dir"):
                continue
            path = os.path.join(r["dir"], "impact_force.csv")
            if not os.path.exists(path):
                continue
            rows = list(csv.DictReader(open(path)))
            t = [float(x["t"]) for x in rows]
            key = "load_f" if rows and "load_f" in rows[0] else "f"  # the load; the net force in an old run
            f = [float(x[key]) / 1e3 for x in rows]
            line, = ax.plot(t, f, lw=0.8, label="seed %s" % r["seed"])
            rock = [float(x.get("load_rock_f") or 0) / 1e3 for x in rows]
            if any(v > 0 for v in rock):
                ax.plot(t, rock, lw=0.7, ls=":", color=line.get_color(), label="seed %s: rock contacts" % r["seed"])
            drawn += 1
        title = "rock content %g %%" % (100 * c)
        total = (counts or {}).get(c, drawn)
        if drawn < total:
            title += " (%d of %d runs drawn)" % (drawn, total)
        ax.set_title(title)
        ax.set_xlabel("t (s)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("impact force: load on the house (kN)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "impact_force_histories.png"), dpi=130)
    plt.close(fig)


def finish(fig, ax, out, xlabel, ylabel, name):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    # Above the axes: inside, it can hide the highest boxes and outliers.
    ax.legend(fontsize=8, loc="lower left", bbox_to_anchor=(0, 1.0), frameon=False)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=130)
    plt.close(fig)


def spread_trend_figure(trend, out):
    """The spread of the peak load per content with its bootstrap 95 % interval (summary.json's spread_trend)."""
    rows = trend.get("contents", [])
    if not rows:
        return
    fig, ax = plt.subplots(figsize=(5, 3.6))
    x = [100 * r["content"] for r in rows]
    y = [r["std_peak_n"] / 1e3 for r in rows]
    lo = [y[k] - r["std_peak_ci95_n"][0] / 1e3 for k, r in enumerate(rows)]
    hi = [r["std_peak_ci95_n"][1] / 1e3 - y[k] for k, r in enumerate(rows)]
    ax.errorbar(x, y, yerr=[lo, hi], fmt="o", capsize=4, label="std over seeds, 95 % bootstrap interval")
    sl, ci = trend.get("slope_n_per_unit_content"), trend.get("slope_ci95_n_per_unit_content")
    if sl is not None:
        xm, ym = sum(x) / len(x), sum(y) / len(y)
        ax.plot([x[0], x[-1]], [ym + sl / 1e5 * (x[0] - xm), ym + sl / 1e5 * (x[-1] - xm)], "--", color="gray",
                label="slope %.0f kN per 10 %% [%.0f, %.0f]" % (sl / 1e4, ci[0] / 1e4, ci[1] / 1e4))
    finish(fig, ax, out, "rock content (%)", "spread of the peak load (kN)", "peak_spread_trend.png")


def main(out):
    runs = list(csv.DictReader(open(os.path.join(out, "peaks.csv"))))
    contents = sorted({float(r["content"]) for r in runs})
    if not contents:
        sys.exit(0)
    load_histories_figure(runs, out)
    fig, ax = plt.subplots(figsize=(5, 3.6))
    peak_key = "peak_impact_load_n" if "peak_impact_load_n" in runs[0] else "peak_impact_force_n"
    data = [[float(r[peak_key]) / 1e3 for r in runs if float(r["content"]) == c] for c in contents]
    # The paper's Fig. 10 marks the mean: the triangle; the line is the median.
    ax.boxplot(data, labels=["%g %%" % (100 * c) for c in contents], showmeans=True)
    top = max([max(d) for d in data if d] or [0.0])
    if top <= 0 or top > 3290 / 3:
        ax.axhline(3290, ls="--", color="gray", lw=1, label="paper, homogeneous (3290 kN)")
    else:
        # The paper's figure is far above ours: on one axis it flattens the boxes.
        ax.plot([], [], ls="--", color="gray", label="paper, homogeneous: 3290 kN (%.1fx the top of this axis)" % (3290 / top))
    finish(fig, ax, out, "rock content", "peak impact force: load (kN)", "peak_force_boxplot.png")
    summary_path = os.path.join(out, "summary.json")
    spread_trend_figure(json.load(open(summary_path)).get("spread_trend", {}) if os.path.exists(summary_path) else {}, out)


if __name__ == "__main__":
    main(sys.argv[1])
