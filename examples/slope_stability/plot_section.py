import json, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
d = json.load(open(sys.argv[1]))
fig, ax = plt.subplots(figsize=(9, 4.5))
sx, sy = zip(*d["surface"])
top = d["surface"]
colors = plt.cm.YlOrBr(np.linspace(0.25, 0.6, max(1, len(d["layers"]))))
xs = np.linspace(sx[0], sx[-1], 400)
above = np.interp(xs, sx, sy)
for k, L in enumerate(d["layers"]):
    bx, by = zip(*L["bottom"])
    below = np.minimum(np.interp(xs, bx, by), above)
    ax.fill_between(xs, below, above, color=colors[k], alpha=0.8,
                    label="%s: c=%.3g, phi=%.3g, gamma=%.3g" % (L["name"], L["cohesion"], L["friction_deg"], L["unit_weight"]))
    above = below
ax.plot(sx, sy, "k-", lw=1.5)
if d.get("piezometric"):
    px, py = zip(*d["piezometric"])
    ax.plot(px, py, "b--", lw=1.2, label="piezometric line")
c = d.get("circle")
if c:
    xa, xb = c["x_entry"], c["x_exit"]
    x = np.linspace(xa, xb, 300)
    y = c["yc"] - np.sqrt(np.maximum(c["r"] ** 2 - (x - c["xc"]) ** 2, 0))
    ax.plot(x, y, "r-", lw=2, label="critical circle, FS = %.3f" % c["fs"])
    ax.plot([xa, c["xc"], xb], [np.interp(xa, sx, sy), c["yc"], np.interp(xb, sx, sy)], "r:", lw=0.8)
    ax.plot(c["xc"], c["yc"], "r+", ms=10)
ax.set_aspect("equal")
ax.set_xlabel("x (m)")
ax.set_ylabel("y (m)")
ax.set_title(d.get("title", "Bishop simplified method"))
ax.legend(loc="upper right", fontsize=7)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=130)
