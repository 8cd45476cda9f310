#!/usr/bin/python3
"""Paper Fig. 7: the best SOM-Bezier trajectories found at delta = 2.5 m and 5 m.

usage: plots/fig7_best.py results/fig6-delta.csv OUT_DIR [--deltas 2.5 5]
Reads the CSV and the solution files its rows point to.
"""
import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402


def main():
    a = sd.arguments(__doc__, lambda p: (
        p.add_argument("--deltas", type=float, nargs="+", default=[2.5, 5.0]),
        p.add_argument("--config", default="som-bezier"),
    ))
    rows = [r for r in sd.read_results(a.results) if r["config"] == a.config]
    fig, axes = plt.subplots(1, len(a.deltas), figsize=(6 * len(a.deltas), 4.3))
    for ax, delta, letter in zip(axes, a.deltas, "abcdef"):
        row = sd.best([r for r in rows if r["delta"] == delta])
        solution = sd.read_solution(sd.solution_path(row))
        sd.draw_locations(ax, sd.read_instance(solution["instance_path"]), delta)
        p = sd.read_path(sd.kept_files(sd.solution_path(row))["path"])
        ax.plot(p[:, 0], p[:, 1], color="tab:red", lw=1.8)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(f"({letter}) δ = {delta:g} m, TTE = {row['tte_s']:.1f} s (seed {int(row['seed'])})")
    sd.save(fig, a.out_dir, "fig7-best")


if __name__ == "__main__":
    main()
