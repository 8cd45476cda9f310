#!/usr/bin/python3
"""A mission on the map: the flown path of a `survplan export --format geojson` file on its longitudes and
latitudes, coloured by speed, with the waypoints and the locations' sensing discs (docs/field.md).

usage: plots/field.py MISSION.geojson OUT.png
"""
import argparse
import json
import math

import matplotlib
import matplotlib.patches
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mission")
    ap.add_argument("out")
    a = ap.parse_args()
    with open(a.mission, encoding="utf-8") as f:
        features = json.load(f)["features"]
    fig, ax = plt.subplots(figsize=(8, 5.2))
    flight = next(f for f in features if f["properties"].get("kind") == "flight")
    lon = [c[0] for c in flight["geometry"]["coordinates"]]
    lat = [c[1] for c in flight["geometry"]["coordinates"]]
    speeds = flight["properties"]["speeds_mps"]
    points = ax.scatter(lon, lat, c=speeds, s=4, cmap="viridis", zorder=3)
    fig.colorbar(points, ax=ax, label="speed [m/s]")
    metres_per_degree = 111_320.0 * math.cos(math.radians(lat[0]))  # east, for the discs
    for f in features:
        kind = f["properties"].get("kind")
        if kind == "flight":
            continue
        x, y = f["geometry"]["coordinates"][:2]
        if kind in ("location", "depot"):
            r = f["properties"]["radius_m"]
            ax.add_patch(matplotlib.patches.Ellipse((x, y), 2 * r / metres_per_degree, 2 * r / 111_200.0,
                                                        fc="tab:blue", alpha=0.15, ec="tab:blue", lw=0.5))
            ax.plot(x, y, "s" if kind == "depot" else "+", color="k", ms=6 if kind == "depot" else 4)
        elif kind == "waypoint":
            ax.plot(x, y, "o", mfc="none", color="tab:red", ms=5)
    ax.set_xlabel("longitude [°]")
    ax.set_ylabel("latitude [°]")
    ax.set_aspect(1.0 / math.cos(math.radians(lat[0])))
    ax.ticklabel_format(useOffset=False)
    ax.set_title(f"{flight['properties']['solver']}, TTE {flight['properties']['tte_s']:.1f} s: "
                 "waypoints (red) inside the sensing discs")
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


if __name__ == "__main__":
    main()
