#!/usr/bin/python3
"""Paper Fig. 10: a 22-location 3D trajectory at low and at high altitude differences, with its horizontal and
vertical speed and acceleration over time against the limits.

usage: plots/fig10_profiles.py results/fig8-altitude.csv OUT_DIR
The trajectory of each best solution is the one the sweep kept beside it (the project's own velocity profile, the
one the verifier checks).
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


def profile(ax, t, horizontal, vertical, limit_h, limit_v, symbol, label):
    """Horizontal and vertical magnitudes over time, each with its limit dashed."""
    for values, limit, name, colour in ((horizontal, limit_h, "horizontal", "tab:blue"),
                                        (vertical, limit_v, "vertical", "tab:orange")):
        ax.plot(t, values, label=f"{name} |{symbol}|", color=colour)
        ax.axhline(limit, color=colour, ls="--", lw=0.8)
    ax.set_ylabel(label)
    ax.legend(fontsize=8, loc="lower right")


def main():
    a = sd.arguments(__doc__, lambda p: p.add_argument("--n", type=float, default=22))
    rows = [r for r in sd.read_results(a.results) if r["n"] == a.n]
    ranges = sorted({(r["altitude_lo"], r["altitude_hi"]) for r in rows})
    shown = [ranges[0], ranges[-1]]
    fig, axes = plt.subplots(3, len(shown), figsize=(6.2 * len(shown), 10), squeeze=False,
                             gridspec_kw={"height_ratios": [1.6, 1, 1]})
    for j, rg in enumerate(shown):
        row = sd.best([r for r in rows if (r["altitude_lo"], r["altitude_hi"]) == rg])
        solution = sd.read_solution(sd.solution_path(row))
        limits = solution["limits"]
        tr = sd.read_trajectory(sd.kept_files(sd.solution_path(row))["trajectory"])
        ax = axes[0][j]
        sd.draw_locations(ax, sd.read_instance(solution["instance_path"]), row["delta"])
        p = np.column_stack([tr["x"], tr["y"], tr["z"]])
        lines = LineCollection(np.stack([p[:-1, :2], p[1:, :2]], axis=1), cmap="RdYlGn_r",
                               norm=plt.Normalize(rg[0], rg[1]), linewidth=1.8)
        lines.set_array(p[:-1, 2])
        ax.add_collection(lines)
        ax.set_aspect("equal")
        ax.autoscale_view()
        fig.colorbar(lines, ax=ax, label="altitude [m]", shrink=0.8)
        ax.set_title(f"{row['instance']}, altitude [{rg[0]:g}, {rg[1]:g}] m, δ = {row['delta']:g} m: "
                     f"TTE {row['tte_s']:.1f} s", fontsize=9)
        t = tr["t"]
        profile(axes[1][j], t, np.hypot(tr["vx"], tr["vy"]), np.abs(tr["vz"]), limits["v_horiz"],
                limits["v_vert"], "v", "speed [m/s]")
        profile(axes[2][j], t, np.hypot(tr["ax"], tr["ay"]), np.abs(tr["az"]), limits["a_horiz"],
                limits["a_vert"], "a", "acceleration [m/s²]")
        axes[2][j].set_xlabel("time [s]")
    sd.save(fig, a.out_dir, "fig10-profiles")


if __name__ == "__main__":
    main()
