"""Collects softening_convergence.sh: a markdown table, the spread of the runout over the
resolutions per softening law, and a plot of runout and final profile against dx."""
import glob, json, os, sys
root = sys.argv[1]
rows = []
for d in sorted(glob.glob(os.path.join(root, "*_0.*"))):
    f = os.path.join(d, "summary.json")
    if not os.path.exists(f):
        continue
    s = json.load(open(f))
    law = os.path.basename(d).split("_")[0]
    rows.append(dict(law=law, dx=s["inputs"]["resolution.dx"], runout=s["runout_m"], height=s["final_height_m"],
                     angle=s["failure_angle_deg"], steps=s["steps"], wall=s["run_s"], dir=d))
rows.sort(key=lambda r: (r["law"], -r["dx"]))
print("| softening | dx [mm] | runout [m] | final height [m] | failure angle [deg] | steps | run [s] |")
print("|---|---|---|---|---|---|---|")
for r in rows:
    print("| %s | %.1f | %.4f | %.4f | %s | %d | %.1f |" % (r["law"], r["dx"] * 1e3, r["runout"], r["height"],
          "%.1f" % r["angle"] if r["angle"] is not None else "-", r["steps"], r["wall"]))
laws = sorted(set(r["law"] for r in rows))
for law in laws:
    g = [r["runout"] for r in rows if r["law"] == law]
    if len(g) > 1:
        print("%s: runout range over dx %.4f m (min %.4f, max %.4f)" % (law, max(g) - min(g), min(g), max(g)))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import csv
except ImportError:
    sys.exit(0)
fig, ax = plt.subplots(1, 2, figsize=(11, 3.8))
for law, mk in zip(laws, "osd^"):
    g = [r for r in rows if r["law"] == law]
    ax[0].plot([r["dx"] * 1e3 for r in g], [r["runout"] for r in g], mk + "-", label=law)
    for r in g:
        prof = os.path.join(r["dir"], "profile.csv")
        if os.path.exists(prof):
            x, h = [], []
            for row in csv.DictReader(open(prof)):
                x.append(float(row["x"])); h.append(float(row["h"]))
            ax[1].step(x, h, where="mid", lw=1, label="%s dx %.1f mm" % (law, r["dx"] * 1e3))
ax[0].set_xscale("log"); ax[0].set_xlabel("dx [mm]"); ax[0].set_ylabel("runout [m]"); ax[0].legend(); ax[0].grid(alpha=0.3)
ax[1].set_xlabel("x [m]"); ax[1].set_ylabel("deposit height [m]"); ax[1].legend(fontsize=6); ax[1].set_ylim(0, 0.11)
fig.suptitle("Softening column (c 300 Pa, phi 21.9 -> 15 deg): local vs regularised (l = 5 mm)")
fig.tight_layout()
fig.savefig(os.path.join(root, "softening_convergence.png"), dpi=110)
print("plot:", os.path.join(root, "softening_convergence.png"))
