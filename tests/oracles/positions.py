#!/usr/bin/python3
"""For the outside geodesy checks of tests/field_oracles_test.sh: pairs each NAV_WAYPOINT of a .plan with the visit
point of the solution it was exported from. Prints one line per waypoint:
    LAT LON ELLIPSOIDAL_HEIGHT  EXPECTED_EAST EXPECTED_NORTH
where the expected east and north are the visit point's, relative to the depot (row 0) that --origin or the map names;
and a first line "HOME LAT LON HEIGHT" with the home position and the ellipsoidal height altitudes are taken above.
Usage: positions.py PLAN SOLUTION ANCHOR_X ANCHOR_Y HOME_HEIGHT [VEHICLE]"""
import json
import sys

plan, solution, ax, ay, h0 = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
vehicle = int(sys.argv[6]) if len(sys.argv) > 6 else None
p = json.load(open(plan))
s = json.load(open(solution))
route = s["vehicles"][vehicle] if vehicle is not None else s
home = p["mission"]["plannedHomePosition"]
print(f"HOME {home[0]:.12f} {home[1]:.12f} {h0}")
visits = route["waypoints"]
depot = visits[0]
if route.get("depot") is not None:
    depot = visits[0]
items = [i for i in p["mission"]["items"] if i["command"] == 16]
# The first visit is the depot itself when the sequence starts there: the mission's take-off stands for it.
if len(visits) == len(items) + 1:
    visits = visits[1:]
assert len(visits) == len(items), (len(visits), len(items))
for item, v in zip(items, visits):
    lat, lon, alt = item["params"][4], item["params"][5], item["params"][6]
    print(f"{lat:.12f} {lon:.12f} {h0 + alt:.6f} {v[0] - ax:.6f} {v[1] - ay:.6f}")
