import csv, json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
t, fx, fy, fz, f = [], [], [], [], []
for r in csv.DictReader(open(out + "/impact_force.csv")):
    t.append(float(r["t"])); fx.append(float(r["fx"]) / 1e3); fy.append(float(r["fy"]) / 1e3)
    fz.append(float(r["fz"]) / 1e3); f.append(float(r["f"]) / 1e3)
fig, ax = plt.subplots(figsize=(7.5, 4))
ax.plot(t, f, "k-", lw=1.5, label="|F|")
ax.plot(t, fx, "r-", lw=0.8, label="Fx (downslope)")
ax.plot(t, fy, "g-", lw=0.8, label="Fy")
ax.plot(t, fz, "b-", lw=0.8, label="Fz")
ax.plot([s["peak_impact_time_s"]], [s["peak_impact_force_n"] / 1e3], "ko", ms=5)
ax.annotate(" peak %.3g kN at %.3f s" % (s["peak_impact_force_n"] / 1e3, s["peak_impact_time_s"]),
            (s["peak_impact_time_s"], s["peak_impact_force_n"] / 1e3), fontsize=8)
ax.set_xlabel("t (s)"); ax.set_ylabel("impact force on the house (kN)")
ax.set_title("F = sum m_k dv_k/dt, mean over %.3g s intervals" % s["inputs"]["time.force_interval"], fontsize=9)
ax.legend(fontsize=8); ax.grid(alpha=0.3)
fig.tight_layout(); fig.savefig(out + "/impact_force.png", dpi=120)
