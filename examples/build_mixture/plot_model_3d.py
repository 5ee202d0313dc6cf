import json, sys, re
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
txt = open(sys.argv[1]).read()
def block(name):
    m = re.search(r'Name="%s"[^>]*>(.*?)</DataArray>' % name, txt, re.S)
    return np.array(m.group(1).split(), dtype=float)
pts = re.search(r'<Points>\s*<DataArray[^>]*>(.*?)</DataArray>', txt, re.S).group(1)
P = np.array(pts.split(), dtype=float).reshape(-1, 3)
T = block("connectivity").astype(int).reshape(-1, 3)
rid = block("rock_id").astype(int)
mj = json.load(open(sys.argv[2]))
fig = plt.figure(figsize=(10, 6))
ax = fig.add_subplot(111, projection="3d")
cmap = plt.cm.tab20
colors = [cmap(i % 20) if i >= 0 else (0.8, 0.2, 0.2, 1.0) for i in rid]
light = np.array([0.3, -0.5, 0.8]); light /= np.linalg.norm(light)
tri = P[T]
n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
shade = 0.45 + 0.55 * np.clip(n @ light, 0, 1)
fc = np.array(colors)[:, :3] * shade[:, None]
ax.add_collection3d(Poly3DCollection(tri, facecolors=fc, edgecolors="none"))
b = mj["body"]; xc, zc, r = b["circle"]; W = mj["width"]
xs = np.linspace(b["x_entry"], b["x_exit"], 60)
zs = zc - np.sqrt(np.maximum(r * r - (xs - xc) ** 2, 0))
for y in (0.0, W):
    ax.plot(xs, [y] * len(xs), zs, "k-", lw=0.8)
x_hi = mj.get("house", {}).get("hi", [b["x_exit"] + 8])[0] + 1
sx0 = np.array(mj["surface"])[:, 0]; sz0 = np.array(mj["surface"])[:, 1]
sx = np.linspace(b["x_entry"] - 1, x_hi, 200); sz = np.interp(sx, sx0, sz0)
for y in (0.0, W):
    ax.plot(sx, [y] * len(sx), sz, color="0.4", lw=0.8)
for x in (b["x_entry"], b["x_exit"]):
    ax.plot([x, x], [0, W], [np.interp(x, sx0, sz0)] * 2, color="0.4", lw=0.8)
ax.set_xlim(b["x_entry"] - 1, x_hi)
ax.set_ylim(-1, W + 1); ax.set_zlim(min(zs) - 1, max(sz) + 1)
ax.set_box_aspect((ax.get_xlim()[1] - ax.get_xlim()[0], W + 2, ax.get_zlim()[1] - ax.get_zlim()[0]))
ax.view_init(elev=28, azim=-62)
ax.set_xlabel("x (m)"); ax.set_ylabel("y (m)"); ax.set_zlabel("z (m)")
ax.set_title(sys.argv[4])
fig.tight_layout()
fig.savefig(sys.argv[3], dpi=130)
