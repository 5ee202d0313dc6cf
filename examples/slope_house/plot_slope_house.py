# Pictures of a slope_house run (velocity field and plastic strain, side views and 3D views
# with the house and the rocks; impact force):
#   /usr/bin/python3 plot_slope_house.py OUT_DIR TOE_X [X_END [Z_FLOOR]]
# The driver copies this script into OUT_DIR and runs it there when matplotlib is found.
import csv, glob, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
out = sys.argv[1]
toe = float(sys.argv[2])
x_end = float(sys.argv[3]) if len(sys.argv) > 3 else None
z_floor = float(sys.argv[4]) if len(sys.argv) > 4 else -1e300
def load(path):
    rows = list(csv.DictReader(open(path)))
    return rows
def kept(rows):
    # Particles that fell through the bedrock are left out (counted in the title).
    return [r for r in rows if float(r["z"]) >= z_floor]
def bodies_of(soil_path):
    # The house and the rocks of the same frame (dem_NNNN.csv beside soil_NNNN.csv).
    path = soil_path.replace("soil_", "dem_")
    rows = load(path) if os.path.exists(path) else []
    return [r for r in rows if r["building"] == "1"], [r for r in rows if r["building"] != "1"]
def xyz(rows):
    return [[float(r[k]) for r in rows] for k in "xyz"]
def draw_bodies_xz(ax, soil_path):
    house, rocks = bodies_of(soil_path)
    for rows, color, label in ((house, "0.35", "house"), (rocks, "k", "rocks")):
        x, _, z = xyz(rows)
        ax.scatter(x, z, s=3, color=color, label=label)
def views_3d(snaps, vmax):
    # Figs. 6-8 of the paper: the slide in 3D with the house and the rocks drawn.
    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401 (registers the projection)
    pick = [snaps[int(round(k * (len(snaps) - 1) / 3.0))] for k in range(4)]
    def panel(ax, path, field, cmap, vmax, title):
        # Drawn in order, rocks and house last: they show through the soil (an x-ray view).
        ax.computed_zorder = False
        all_rows = load(path)
        rows = kept(all_rows)
        xs, ys, zs = xyz(rows)
        sc = ax.scatter(xs, ys, zs, c=[float(r[field]) for r in rows], s=1, cmap=cmap, vmin=0, vmax=vmax,
                        depthshade=False)
        house, rocks = bodies_of(path)
        ax.scatter(*xyz(house), s=2, color="0.45", depthshade=False)
        if field == "speed":
            ax.scatter(*xyz(rocks), c=[float(r["speed"]) for r in rocks], s=4, cmap=cmap, vmin=0, vmax=vmax,
                       edgecolors="k", linewidths=0.2, depthshade=False)
        else:
            ax.scatter(*xyz(rocks), s=4, color="0.2", depthshade=False)
        ax.set_title(title % float(all_rows[0]["t"]), fontsize=9)
        ax.set_xlabel("x (m)", fontsize=7); ax.set_ylabel("y (m)", fontsize=7); ax.set_zlabel("z (m)", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.view_init(elev=28, azim=-60)
        try:
            ax.set_box_aspect((max(xs) - min(xs) + 1, max(ys) - min(ys) + 1, max(zs) - min(zs) + 1))
        except (AttributeError, ValueError):
            pass
        return sc
    fig = plt.figure(figsize=(12, 8.5))
    for k, path in enumerate(pick):
        ax = fig.add_subplot(2, 2, k + 1, projection="3d")
        sc = panel(ax, path, "speed", "jet", vmax, "t = %.2f s: speed (soil and rocks), house grey")
    fig.colorbar(sc, ax=fig.axes, label="speed (m/s)", shrink=0.5)
    fig.savefig(os.path.join(out, "velocity_field_3d.png"), dpi=110)
    last = snaps[-1]
    kmax = max([float(r["kappa"]) for r in kept(load(last))] or [1.0]) or 1.0
    fig = plt.figure(figsize=(9, 6))
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    sc = panel(ax, last, "kappa", "inferno_r", kmax,
               "accumulated plastic shear strain at t = %.2f s; house and rocks grey")
    fig.colorbar(sc, ax=ax, label="kappa", shrink=0.6)
    fig.savefig(os.path.join(out, "plastic_strain_3d.png"), dpi=120)
snaps = sorted(glob.glob(os.path.join(out, "snapshots", "soil_*.csv")))
if snaps:
    first = load(snaps[0])
    xlo = min(float(r["x"]) for r in first) - 2
    xhi = x_end + 1 if x_end else max(float(r["x"]) for r in first) + 20
    zlo, zhi = -2, max(float(r["z"]) for r in first) + 2
    pick = [snaps[int(round(k * (len(snaps) - 1) / 3.0))] for k in range(4)]
    fig, axes = plt.subplots(4, 1, figsize=(10, 9), sharex=True)
    vmax = max(max(float(r["speed"]) for r in kept(load(p))) for p in pick) or 1.0
    for ax, path in zip(axes, pick):
        rows = load(path)
        keep = kept(rows)
        x = [float(r["x"]) for r in keep]; z = [float(r["z"]) for r in keep]
        s = [float(r["speed"]) for r in keep]
        sc = ax.scatter(x, z, c=s, s=3, cmap="jet", vmin=0, vmax=vmax)
        draw_bodies_xz(ax, path)
        lost = len(rows) - len(keep)
        ax.set_title("t = %.2f s%s" % (float(rows[0]["t"]), " (%d particles below the bedrock not shown)" % lost if lost else ""), fontsize=9)
        ax.set_xlim(xlo, xhi); ax.set_ylim(zlo, zhi)
        ax.set_aspect("equal"); ax.set_ylabel("z (m)")
        ax.axvline(toe, color="gray", lw=0.5)
    axes[-1].set_xlabel("x (m)")
    fig.colorbar(sc, ax=axes, label="speed (m/s)", shrink=0.6)
    fig.savefig(os.path.join(out, "velocity_field.png"), dpi=120)
    rows = kept(load(snaps[-1]))
    fig, ax = plt.subplots(figsize=(10, 3.2))
    sc = ax.scatter([float(r["x"]) for r in rows], [float(r["z"]) for r in rows],
                    c=[float(r["kappa"]) for r in rows], s=2, cmap="inferno_r")
    ax.set_aspect("equal"); ax.set_xlabel("x (m)"); ax.set_ylabel("z (m)")
    ax.set_xlim(xlo, xhi); ax.set_ylim(zlo, zhi)
    ax.set_title("accumulated plastic shear strain at the end")
    fig.colorbar(sc, ax=ax, label="kappa")
    draw_bodies_xz(ax, snaps[-1])
    fig.tight_layout(); fig.savefig(os.path.join(out, "plastic_strain.png"), dpi=120)
    views_3d(snaps, vmax)
f = os.path.join(out, "impact_force.csv")
if os.path.exists(f):
    rows = load(f)
    fig, ax = plt.subplots(figsize=(6, 3.4))
    t = [float(r["t"]) for r in rows]
    if rows and "load_f" in rows[0]:
        # The impact force as the paper defines it: the slide's load (soil + rocks) on the house.
        ax.plot(t, [float(r["load_f"]) / 1e3 for r in rows], label="load |F| (impact force)")
        ax.plot(t, [float(r["load_fx"]) / 1e3 for r in rows], lw=0.7, label="load Fx")
        if "load_rock_f" in rows[0]:  # the load's parts
            ax.plot(t, [float(r["load_soil_f"]) / 1e3 for r in rows], lw=0.7, ls="--", label="soil part |F|")
            ax.plot(t, [float(r["load_rock_f"]) / 1e3 for r in rows], lw=0.9, color="k", label="rock part |F|")
        ax.plot(t, [float(r["f"]) / 1e3 for r in rows], lw=0.6, color="gray", alpha=0.7, label="net |M dV/dt|")
    else:
        ax.plot(t, [float(r["f"]) / 1e3 for r in rows], label="|F| (net)")
        ax.plot(t, [float(r["fx"]) / 1e3 for r in rows], lw=0.7, label="Fx (net)")
    ax.axhline(3290, ls="--", color="gray", lw=1, label="paper, homogeneous peak")
    ax.set_xlabel("t (s)"); ax.set_ylabel("impact force on the house (kN)")
    ax.legend(fontsize=8); ax.grid(alpha=0.3)
    fig.tight_layout(); fig.savefig(os.path.join(out, "impact_force.png"), dpi=130)
