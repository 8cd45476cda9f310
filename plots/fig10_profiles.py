#!/usr/bin/python3
"""Paper Fig. 10: a 22-location 3D trajectory at low and at high altitude differences, with its horizontal and
vertical speed and acceleration over time against the limits.

usage: plots/fig10_profiles.py results/fig8-altitude.csv OUT_DIR [--survplan build/release/app/survplan]
The trajectory of each best solution is exported by `survplan evaluate --trajectory` (the project's own velocity
profile, the one the verifier checks) from a copy of the solution file.
"""
import argparse
import os
import shutil
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

import sweep_data as sd  # noqa: E402


def trajectory(survplan, solution_file, work):
    copy = os.path.join(work, os.path.basename(solution_file))
    shutil.copy(solution_file, copy)
    # The copy's instance path is relative to the original's folder; evaluate needs only the path.
    out = os.path.join(work, "trajectory.csv")
    subprocess.run([survplan, "evaluate", copy, "--trajectory", out, "--dt", "0.02"], check=True,
                   stdout=subprocess.DEVNULL)
    return sd.read_trajectory(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("out_dir")
    ap.add_argument("--survplan", default="build/release/app/survplan")
    ap.add_argument("--n", type=float, default=22)
    a = ap.parse_args()
    rows = [r for r in sd.read_results(a.results) if r["n"] == a.n]
    ranges = sorted({(r["altitude_lo"], r["altitude_hi"]) for r in rows})
    shown = [ranges[0], ranges[-1]]
    fig, axes = plt.subplots(3, len(shown), figsize=(6.2 * len(shown), 10), squeeze=False,
                             gridspec_kw={"height_ratios": [1.6, 1, 1]})
    with tempfile.TemporaryDirectory() as work:
        for j, rg in enumerate(shown):
            row = sd.best([r for r in rows if (r["altitude_lo"], r["altitude_hi"]) == rg])
            solution = sd.read_solution(sd.solution_path(row))
            limits = solution["limits"]
            tr = trajectory(a.survplan, sd.solution_path(row), work)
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
            v_h = np.hypot(tr["vx"], tr["vy"])
            a_h = np.hypot(tr["ax"], tr["ay"])
            ax = axes[1][j]
            ax.plot(t, v_h, label="horizontal |v|", color="tab:blue")
            ax.plot(t, np.abs(tr["vz"]), label="vertical |v|", color="tab:orange")
            ax.axhline(limits["v_horiz"], color="tab:blue", ls="--", lw=0.8)
            ax.axhline(limits["v_vert"], color="tab:orange", ls="--", lw=0.8)
            ax.set_ylabel("speed [m/s]")
            ax.legend(fontsize=8, loc="lower right")
            ax = axes[2][j]
            ax.plot(t, a_h, label="horizontal |a|", color="tab:blue")
            ax.plot(t, np.abs(tr["az"]), label="vertical |a|", color="tab:orange")
            ax.axhline(limits["a_horiz"], color="tab:blue", ls="--", lw=0.8)
            ax.axhline(limits["a_vert"], color="tab:orange", ls="--", lw=0.8)
            ax.set_ylabel("acceleration [m/s²]")
            ax.set_xlabel("time [s]")
            ax.legend(fontsize=8, loc="lower right")
    sd.save(fig, a.out_dir, "fig10-profiles")


if __name__ == "__main__":
    main()
