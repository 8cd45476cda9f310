#!/usr/bin/python3
"""The best 3-vehicle SOM-Bezier plans of a team sweep, one panel per delta: each vehicle's path, its depot, the
locations and their neighbourhoods.

usage: plots/team_plan.py results/team-3depots.csv OUT_DIR [--deltas 2.5 5] [--config som-bezier]
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

COLOURS = ["tab:red", "tab:blue", "tab:green", "tab:purple", "tab:orange"]


def main():
    a = sd.arguments(__doc__, lambda p: (
        p.add_argument("--deltas", type=float, nargs="+", default=[2.5, 5.0]),
        p.add_argument("--config", default="som-bezier"),
    ))
    rows = [r for r in sd.feasible(sd.read_results(a.results)) if r["config"] == a.config and r["solution_file"]]
    fig, axes = plt.subplots(1, len(a.deltas), figsize=(6 * len(a.deltas), 4.6), squeeze=False)
    for ax, delta, letter in zip(axes[0], a.deltas, "abcdef"):
        row = sd.best([r for r in rows if r["delta"] == delta])
        solution = sd.read_solution(sd.solution_path(row))
        locations = sd.read_instance(solution["instance_path"])
        depots = solution["depots"]
        for i, (x, y, _, radius) in enumerate(locations):
            if i in depots:
                continue
            ax.add_patch(Circle((x, y), radius if radius is not None else delta, color="gold", alpha=0.35, lw=0))
            ax.plot(x, y, "o", color="black", ms=3.5, zorder=3)
        paths = sd.read_team_path(sd.kept_files(sd.solution_path(row))["path"])
        for k, vehicle in enumerate(solution["vehicles"]):
            colour = COLOURS[k % len(COLOURS)]
            x, y = locations[depots[k]][:2]
            ax.plot(x, y, "s", color=colour, ms=8, zorder=4)
            if k in paths:
                p = paths[k]
                ax.plot(p[:, 0], p[:, 1], color=colour, lw=1.8, label=f"vehicle {k + 1}: {vehicle['tte_s']:.1f} s")
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.legend(fontsize=8, loc="upper right")
        ax.set_title(f"({letter}) δ = {delta:g} m, mission time {row['tte_s']:.1f} s (seed {int(row['seed'])})")
    sd.save(fig, a.out_dir, "team-plan")


if __name__ == "__main__":
    main()
