import csv, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
rows = list(csv.DictReader(open(sys.argv[1])))
def pick(kind):
    r = [q for q in rows if q["kind"] == kind]
    return ([float(q["x"]) for q in r], [float(q["y"]) for q in r], [float(q["z"]) for q in r], [int(q["id"]) for q in r])
fig, axs = plt.subplots(2, 1, figsize=(10, 7.5), gridspec_kw={"height_ratios": [1.4, 1]})
soil, bnd, rock, house = pick("soil"), pick("boundary"), pick("rock"), pick("house")
ax = axs[0]
ax.scatter(bnd[0], bnd[2], s=0.5, c="0.3", label="boundary")
ax.scatter(soil[0], soil[2], s=1.0, c="#d9b36c", label="soil (SPH)")
ax.scatter(rock[0], rock[2], s=2.0, c=rock[3], cmap="tab20", label="rocks (DEM)")
ax.scatter(house[0], house[2], s=1.5, c="tab:red", label="house (DEM)")
ax.set_aspect("equal"); ax.set_xlabel("x (m)"); ax.set_ylabel("z (m)")
ax.set_title(sys.argv[3])
ax.legend(loc="upper right", fontsize=7, markerscale=4)
ax = axs[1]
ax.scatter(soil[0], soil[1], s=1.0, c="#d9b36c")
ax.scatter(rock[0], rock[1], s=2.0, c=rock[3], cmap="tab20")
ax.scatter(house[0], house[1], s=1.5, c="tab:red")
ax.set_aspect("equal"); ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)")
ax.set_title("plan view (rock particles drawn over the soil)")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=130)
