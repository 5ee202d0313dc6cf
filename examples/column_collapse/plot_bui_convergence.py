"""Bui 2008 column at several spacings against the experiment: table (stdout, Markdown) and
surfaces.png in the first argument's folder. Usage: plot_bui_convergence.py OUT RUN_DIR..."""
import csv, json, sys
out, runs = sys.argv[1], sys.argv[2:]
rows = []
for r in runs:
    s = json.load(open(r + "/summary.json"))
    rows.append((s["inputs"]["resolution.dx"], r, s))
rows.sort(key=lambda t: -t[0])
keys = [("final_height_m", "final height [m]", 1, "%.4f"), ("front_2cm_m", "2 cm front [m]", 1, "%.4f"),
        ("front_1cm_m", "1 cm front [m]", 1, "%.4f"), ("max_surface_deviation_m", "max abs dh, x <= 0.40 [mm]", 1e3, "%.1f"),
        ("surface_error_pd", "Pd [%]", 100, "%.2f"), ("failure_line_angle_deg", "failure line [deg]", 1, "%.1f"),
        ("failure_line_foot_m", "foot [m]", 1, "%.3f"), ("toe_m", "toe, not gated [m]", 1, "%.3f"),
        ("final_max_speed_mps", "max speed at end [m/s]", 1, "%.1e")]
print("| dx [mm] | " + " | ".join(k[1] for k in keys) + " | steps |")
print("|---" * (len(keys) + 2) + "|")
for dx, _, s in rows:
    cells = []
    for k, _, f, fmt in keys:
        v = s.get(k)
        c = (fmt % (v * f)) if v is not None else "n/a"
        chk = s.get("checks", {}).get(k)
        cells.append(c + ("" if chk is None else (" pass" if chk["pass"] else " **miss**")))
    print("| %g | %s | %d |" % (dx * 1e3, " | ".join(cells), s["steps"]))
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit(0)
fig, ax = plt.subplots(figsize=(9, 3.6))
first = True
for dx, r, s in rows:
    cmp = list(csv.DictReader(open(r + "/surface_vs_experiment.csv")))
    if first:
        ax.plot([float(c["x_m"]) for c in cmp], [float(c["h_experiment_m"]) for c in cmp], "ko", ms=4,
                label="experiment, Bui et al. 2008 (digitized +-1 mm)")
        fl = s.get("experiment_failure_line")
        if fl:
            ax.plot(fl["x_m"], fl["y_m"], "ks", ms=4, mfc="none", label="experimental failure line")
        ax.plot([0, 0.2, 0.2], [0.1, 0.1, 0], "k--", lw=0.7)
        first = False
    line, = ax.plot([float(c["x_m"]) for c in cmp], [float(c["h_sph_m"]) for c in cmp], ".-", lw=1,
                    label="SPH dx = %g mm: Pd %.1f %%, fronts %.3f / %.3f m" % (dx * 1e3, 100 * s["surface_error_pd"], s["front_2cm_m"], s["front_1cm_m"]))
    pts = list(csv.DictReader(open(r + "/failure_line.csv")))
    ax.plot([float(p["x_m"]) for p in pts], [float(p["y_m"]) for p in pts], "+", color=line.get_color(), ms=4,
            label="SPH failure line dx = %g mm: %.1f deg, foot %.3f m" % (dx * 1e3, s["failure_line_angle_deg"], s["failure_line_foot_m"]))
ax.set_xlim(0, 0.52); ax.set_ylim(0, 0.125); ax.set_aspect("equal")
ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)"); ax.legend(fontsize=6, loc="upper right")
ax.set_title("Bui 2008 column a = 0.5 (rho 2650, E 0.84 MPa, phi 19.8), final state at 1 s", fontsize=9)
fig.tight_layout(); fig.savefig(out + "/surfaces.png", dpi=130)
