#!/usr/bin/python3
"""Draw a solution's trajectory seen from above, coloured by horizontal speed, with the sensing locations.

usage: plots/trajectory.py INSTANCE SOLUTION.json TRAJECTORY.csv OUT.png [--title TEXT]
Reads only the instance, the solution file and the trajectory CSV; writes OUT (PNG) and the same name as PDF.
"""
import argparse
import json

import sweep_data as sd  # noqa: I001  (sets the file backend first)
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("instance")
    ap.add_argument("solution")
    ap.add_argument("trajectory")
    ap.add_argument("out")
    ap.add_argument("--title", default=None)
    a = ap.parse_args()

    with open(a.solution) as f:
        solution = json.load(f)
    tr = sd.read_trajectory(a.trajectory)
    speed = np.hypot(tr["vx"], tr["vy"])

    fig, ax = plt.subplots(figsize=(7, 4.6))
    points = np.column_stack([tr["x"], tr["y"]]).reshape(-1, 1, 2)
    lines = LineCollection(np.concatenate([points[:-1], points[1:]], axis=1), cmap="viridis",
                           norm=plt.Normalize(0, solution["limits"]["v_horiz"]), linewidth=2.2)
    lines.set_array(speed[:-1])
    ax.add_collection(lines)
    fig.colorbar(lines, ax=ax, label="horizontal speed [m/s]")
    sd.draw_locations(ax, sd.read_instance(a.instance), solution.get("delta", 0.0), colour="green", size=5)
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    title = a.title or f"{solution['solver']}: TTE {solution['tte_s']:.2f} s, length {solution['length_m']:.1f} m"
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(a.out, dpi=130)
    fig.savefig(a.out.rsplit(".", 1)[0] + ".pdf")


if __name__ == "__main__":
    main()
