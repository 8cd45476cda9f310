#!/usr/bin/python3
# A CETSP tour checked without the project's code: every disk of a Mennell-format file (x y z radius demand, the
# depot in a trailing "//Depot is X, Y, Z" or "//Depot: X, Y, Z" comment) must lie within its radius of the closed
# polygon of a survplan solution's path lines, read in the plane; prints the polygon's length, whether it starts at
# the depot and is closed, and the worst miss (negative: every disk met). Exit 1 if a disk is missed by more than
# 1e-6 m or the tour does not start and end at the depot.
#   /usr/bin/python3 bench/check_cetsp_tour.py INSTANCE SOLUTION.json
import json
import math
import re
import sys

instance, solution = sys.argv[1], sys.argv[2]
disks, depot = [], None
for line in open(instance):
    m = re.search(r"[Dd]epot(?: is|:)\s*([-\d.eE+]+)\s*,\s*([-\d.eE+]+)", line)
    if m:
        depot = (float(m.group(1)), float(m.group(2)))
    if line.startswith("//") or not line.strip():
        continue
    x, y, _, r = map(float, line.split()[:4])
    disks.append((x, y, r))
legs = [(tuple(p["from"][:2]), tuple(p["to"][:2])) for p in json.load(open(solution))["path"]]


def distance(c, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    squared = dx * dx + dy * dy
    u = 0.0 if squared == 0.0 else max(0.0, min(1.0, ((c[0] - a[0]) * dx + (c[1] - a[1]) * dy) / squared))
    return math.hypot(c[0] - a[0] - u * dx, c[1] - a[1] - u * dy)


length = sum(math.dist(a, b) for a, b in legs)
worst = max(min(distance((x, y), a, b) for a, b in legs) - r for x, y, r in disks)
at_depot = depot is not None and math.dist(legs[0][0], depot) < 1e-9 and math.dist(legs[-1][1], depot) < 1e-9
print(f"{len(disks)} disks, {len(legs)} legs, length {length:.6f} m, from and to the depot {at_depot}, "
      f"worst miss {worst:.3e} m")
sys.exit(0 if at_depot and worst <= 1e-6 else 1)
