"""Collects the convergence runs of convergence.sh: a table (markdown) and a plot."""
import glob, json, math, os, sys
root = sys.argv[1]
rows = []
for f in sorted(glob.glob(os.path.join(root, "*", "summary.json"))):
    s = json.load(open(f))
    rows.append(dict(kernel=s["kernel"], scalar=s["scalar"], dx=s["inputs"]["resolution.dx"],
                     runout=s["runout_m"], front=s.get("deposit_front_m", float("nan")), height=s["final_height_m"], angle=s["failure_angle_deg"],
                     n=s["soil_particles"], steps=s["steps"], wall=s["run_s"], rate=s["soil_particle_steps_per_s"]))
rows.sort(key=lambda r: (r["kernel"], r["scalar"], -r["dx"]))
print("| kernel | scalar | dx [mm] | soil particles | steps | runout [m] | deposit front (H0/5 thick) [m] | final height [m] | failure angle [deg] | run [s] | soil particle-steps/s |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    print("| %s | %s | %.1f | %d | %d | %.4f | %.4f | %.4f | %s | %.1f | %.3g |" % (
        r["kernel"], r["scalar"], r["dx"] * 1e3, r["n"], r["steps"], r["runout"], r["front"], r["height"],
        "%.1f" % r["angle"] if r["angle"] is not None else "-", r["wall"], r["rate"]))
# Observed order from three resolutions (ratio 2): p = log2(|r1 - r2| / |r2 - r3|).
groups = {}
for r in rows:
    groups.setdefault((r["kernel"], r["scalar"]), []).append(r)
for key, g in groups.items():
    g.sort(key=lambda r: -r["dx"])
    if len(g) == 3:
        d1, d2 = g[0]["runout"] - g[1]["runout"], g[1]["runout"] - g[2]["runout"]
        p = math.log2(abs(d1 / d2)) if d2 != 0 and d1 != 0 else float("nan")
        print("%s %s: runout differences %.4f, %.4f -> observed order %.2f (%s)" % (
            key[0], key[1], d1, d2, p, "monotone" if d1 * d2 > 0 else "not monotone"))
        f1, f2 = g[0]["front"] - g[1]["front"], g[1]["front"] - g[2]["front"]
        pf = math.log2(abs(f1 / f2)) if f2 != 0 and f1 != 0 else float("nan")
        print("%s %s: deposit-front differences %.4f, %.4f -> observed order %.2f (%s)" % (
            key[0], key[1], f1, f2, pf, "monotone" if f1 * f2 > 0 else "not monotone"))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.4))
    for key, g in groups.items():
        g.sort(key=lambda r: -r["dx"])
        lab = "%s, %s" % key
        line, = ax[0].plot([r["dx"] * 1e3 for r in g], [r["runout"] for r in g], "o-", label=lab + ": toe")
        ax[0].plot([r["dx"] * 1e3 for r in g], [r["front"] for r in g], "s--", color=line.get_color(),
                   label=lab + ": front H0/5 thick")
        ax[1].loglog([r["n"] for r in g], [r["wall"] for r in g], "o-", label=lab)
    ax[0].axhspan(0.32, 0.38, color="steelblue", alpha=0.2, label="Lube-Lajeunesse")
    ax[0].set_xlabel("dx (mm)"); ax[0].set_ylabel("toe / front (m)"); ax[0].invert_xaxis(); ax[0].legend(fontsize=7)
    ax[1].set_xlabel("soil particles"); ax[1].set_ylabel("run time (s)")
    fig.tight_layout()
    out = os.path.join(root, "convergence.png")
    fig.savefig(out, dpi=120)
    print("plot:", out)
except ImportError:
    print("no matplotlib: table only")
