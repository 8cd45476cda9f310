#!/usr/bin/python3
"""Draw a solution's trajectory seen from above, coloured by horizontal speed, with the sensing locations.

usage: plots/trajectory.py INSTANCE SOLUTION.json TRAJECTORY.csv OUT.png [--title TEXT]
Reads only the instance, the solution file and the trajectory CSV; writes OUT (PNG) and the same name as PDF.
"""
import argparse
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402


def read_instance(path):
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.split("#", 1)[0].split()
            if not line:
                continue
            try:
                rows.append([float(v) for v in line])
            except ValueError:
                sys.exit(f"{path}:{number}: not a number")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("instance")
    ap.add_argument("solution")
    ap.add_argument("trajectory")
    ap.add_argument("out")
    ap.add_argument("--title", default=None)
    a = ap.parse_args()

    locations = read_instance(a.instance)
    with open(a.solution) as f:
        solution = json.load(f)
    with open(a.trajectory) as f:
        data = np.array([[float(v) for v in row] for row in list(csv.reader(f))[1:]])
    x, y = data[:, 1], data[:, 2]
    speed = np.hypot(data[:, 4], data[:, 5])

    fig, ax = plt.subplots(figsize=(7, 4.6))
    points = np.column_stack([x, y]).reshape(-1, 1, 2)
    lines = LineCollection(np.concatenate([points[:-1], points[1:]], axis=1), cmap="viridis",
                           norm=plt.Normalize(0, solution["limits"]["v_horiz"]), linewidth=2.2)
    lines.set_array(speed[:-1])
    ax.add_collection(lines)
    fig.colorbar(lines, ax=ax, label="horizontal speed [m/s]")
    delta = solution.get("delta", 0.0)
    for i, row in enumerate(locations):
        radius = row[3] if len(row) > 3 else (0.0 if i == 0 else delta)
        if radius > 0:
            ax.add_patch(Circle((row[0], row[1]), radius, color="gold", alpha=0.35, lw=0))
        ax.plot(row[0], row[1], "s" if i == 0 else "o", color="darkred" if i == 0 else "green", ms=5)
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
