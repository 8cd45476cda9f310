#!/usr/bin/python3
"""An external planner for survplan, written with its Python module: the shortest tour through the locations'
centres (exact ETSP), each location's point pulled towards its neighbours within its radius, and a smooth closed
chain of Catmull-Rom Bézier curves through those points. Honest and simple: the harness times and verifies it with
the common profile, like every built-in solver.

usage: catmull_rom_planner.py INSTANCE OUT.json [--delta D] [--limits vh,ah,vv,av] [--seed S] [--pulls K]
"""
import argparse
import os
import sys

import numpy as np

try:
    import survplan
except ImportError:  # run from a source checkout: the module of the release build
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "release", "python"))
    import survplan


def radii(instance, delta):
    """Each location's sensing radius: its own where the file gives one, else 0 at the depot and delta elsewhere."""
    return np.array([r if r is not None else (0.0 if i == 0 else delta) for i, r in enumerate(instance.radii)])


def plan(instance, delta, limits, seed=0, pulls=10):
    centres = instance.positions
    order = survplan.etsp_order(centres)
    c, r = centres[order], radii(instance, delta)[order] * (1.0 - 1e-6)
    points = c.copy()
    for _ in range(pulls):  # towards the midpoint of the neighbours, never beyond the radius
        target = 0.5 * (np.roll(points, 1, axis=0) + np.roll(points, -1, axis=0)) - c
        norm = np.linalg.norm(target, axis=1, keepdims=True)
        points = c + target * np.minimum(1.0, r[:, None] / np.maximum(norm, 1e-12))
    path = survplan.catmull_rom_tour(points)
    return survplan.Solution(path, sequence=order, waypoints=points, limits=limits, delta=delta,
                             solver="catmull-rom-py", seed=seed)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("instance")
    ap.add_argument("out")
    ap.add_argument("--delta", type=float, default=0.0)
    ap.add_argument("--limits", default="5,2,1,1")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--pulls", type=int, default=10)
    a = ap.parse_args()
    try:
        solution = plan(survplan.read_instance(a.instance), a.delta, survplan.Limits.parse(a.limits), a.seed, a.pulls)
        solution.evaluated().write(a.out)
    except ValueError as e:
        sys.exit(f"catmull_rom_planner: {e}")


if __name__ == "__main__":
    main()
