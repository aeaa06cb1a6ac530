"""Plot the closed level curves of a mesh, coloured by level, with matplotlib.

    python3 plot_curves.py MESH.off [OUT.png]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import cgal_bof

mesh, out = pathlib.Path(sys.argv[1]), sys.argv[2] if len(sys.argv) > 2 else "curves.png"
V, F, _ = cgal_bof.read_mesh(str(mesh))  # prepared numpy arrays: float64 n x 3, int64 m x 3

curves = cgal_bof.closed_curves(V, F)  # [(level, 100 x 3 array: unit length, centred)]
levels = sorted({level for level, _ in curves})
picked = levels[:: max(1, len(levels) // 6)][:6]  # six levels from the centre to the extremities
shown = [c for level in picked for c in [c for c in curves if c[0] == level][:4]]  # up to four curves each
cols = 4
fig, axes = plt.subplots((len(shown) + cols - 1) // cols, cols, figsize=(2 * cols, 2 * ((len(shown) + cols - 1) // cols)),
                         subplot_kw={"projection": "3d"}, squeeze=False)
for ax, (level, c) in zip(axes.flat, shown):  # one row per level when each has four
    closed = np.vstack([c, c[:1]])
    ax.plot(closed[:, 0], closed[:, 1], closed[:, 2], color=plt.cm.viridis(level / 25))
    ax.set_title(f"level {level}", fontsize=8)
    ax.set_axis_off()
for ax in axes.flat[len(shown):]:
    ax.set_axis_off()
fig.suptitle(f"{mesh.name}: {len(curves)} closed curves on {len(levels)} levels")
fig.savefig(out, dpi=80)
print(f"{mesh.name}: {len(curves)} curves, levels {levels[0]}..{levels[-1]}, {len(shown)} drawn into {out}")
