#!/usr/bin/python3
"""Paper Fig. 9: the best 3D SOM-Bezier trajectories for each n at low and high altitude differences, seen from
above and coloured by altitude (green low, red high).

usage: plots/fig9_best3d.py results/fig8-altitude.csv OUT_DIR
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402

import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


def main():
    a = sd.arguments(__doc__)
    rows = sd.read_results(a.results)
    ranges = sorted({(r["altitude_lo"], r["altitude_hi"]) for r in rows})
    shown = [ranges[0], ranges[-1]]
    sizes = sorted({r["n"] for r in rows})
    fig, axes = plt.subplots(len(shown), len(sizes), figsize=(5.2 * len(sizes), 3.8 * len(shown)), squeeze=False)
    norm = plt.Normalize(min(lo for lo, _ in shown), max(hi for _, hi in shown))
    lines = None
    for i, rg in enumerate(shown):
        for j, n in enumerate(sizes):
            ax = axes[i][j]
            row = sd.best([r for r in rows if r["n"] == n and (r["altitude_lo"], r["altitude_hi"]) == rg])
            solution = sd.read_solution(sd.solution_path(row))
            sd.draw_locations(ax, sd.read_instance(solution["instance_path"]), row["delta"])
            p = sd.read_path(sd.kept_files(sd.solution_path(row))["path"])
            segments = np.stack([p[:-1, :2], p[1:, :2]], axis=1)
            lines = LineCollection(segments, cmap="RdYlGn_r", norm=norm, linewidth=1.8)
            lines.set_array(0.5 * (p[:-1, 2] + p[1:, 2]))
            ax.add_collection(lines)
            ax.set_aspect("equal")
            ax.autoscale_view()
            ax.set_title(f"n = {int(n)}, altitude [{rg[0]:g}, {rg[1]:g}] m: TTE {row['tte_s']:.1f} s", fontsize=9)
    fig.colorbar(lines, ax=axes, label="altitude [m]", shrink=0.8)
    sd.save(fig, a.out_dir, "fig9-best3d")


if __name__ == "__main__":
    main()
