import csv, json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
s = json.load(open(out + "/summary.json"))
t, d, f = [], [], []
for r in csv.DictReader(open(out + "/contact.csv")):
    if float(r["overlap_m"]) > 0 or float(r["force_n"]) != 0:
        t.append(float(r["t_s"]) * 1e6); d.append(float(r["overlap_m"]) * 1e6); f.append(float(r["force_n"]) / 1e3)
fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(t, f, "b.-", ms=3, label="contact force (kN)")
ax.axhline(s["max_force_hertz_n"] / 1e3, color="b", ls=":", lw=0.8, label="elastic Hertz F_max")
ax2 = ax.twinx()
ax2.plot(t, d, "r.-", ms=3, label="overlap (um)")
ax2.axhline(s["max_overlap_hertz_m"] * 1e6, color="r", ls=":", lw=0.8)
ax.set_xlabel("t (us)"); ax.set_ylabel("force (kN)"); ax2.set_ylabel("overlap (um)")
ax.set_title("%s damping, e target %.2f -> %.4f; t_c %.4g s (Hertz %.4g s)" % (
    s["inputs"]["contact.damping"], s["inputs"]["contact.restitution"], s["restitution"], s["contact_time_s"],
    s["contact_time_hertz_s"]), fontsize=9)
h1, l1 = ax.get_legend_handles_labels(); h2, l2 = ax2.get_legend_handles_labels()
ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper right")
fig.tight_layout(); fig.savefig(out + "/contact.png", dpi=120)
