#!/usr/bin/python3
"""Checks mission files by the rules of the programs that load them, written here from their published sources, not
from survplan's writer or reader:

QGroundControl (github.com/mavlink/qgroundcontrol, src/):
  - Plan files: PlanMasterController::loadFromFile via JsonHelper::validateExternalQGCJSONFile -- fileType "Plan",
    a groundStation string, a version no newer than 1; the objects mission, geoFence and rallyPoints.
  - MissionController::_loadJsonMissionFileV2 -- mission.version 2; plannedHomePosition an array (lat, lon and the
    altitude it requires, JsonHelper::loadGeoCoordinate), items an array, firmwareType a number; vehicleType,
    cruiseSpeed, hoverSpeed and globalPlanAltitudeMode numbers where present; each item an object with a string type,
    "SimpleItem" or "ComplexItem" (a complexItemType string), anything else "Unknown item type"; every DO_JUMP's
    target doJumpId present ("Could not find doJumpId").
  - MissionItem::load(QJsonObject) -- a SimpleItem's command and frame numbers, autoContinue a bool, params an array
    of 7 (null for NaN).
  - MissionController::_loadTextMissionFile and MissionItem::load(QTextStream) -- the first line "QGC WPL 110" (three
    words split at spaces), then lines of 12 tab-separated fields: index, current, frame, command, param1..7,
    autocontinue; item 0 is the planned home (version 110).
MAVLink (mavlink.io, common.xml): the commands and frames are known numbers, latitude -90..90 and longitude -180..180
for the navigation commands in global frames; MAV_CMD_DO_CHANGE_SPEED's speed is -1 (no change) or positive.

With --max-speed V, a speed item above V m/s (the vehicle's horizontal limit) breaks a rule too.
Prints one line per broken rule and exits 1 if a file breaks any; with --expect-broken, exits 1 if a file breaks none.
Usage: check_mission.py [--expect-broken] [--max-speed V] FILE...
"""
import json
import math
import sys

NAV_COMMANDS = {16, 17, 18, 19, 20, 21, 22, 82, 84, 85, 93, 94, 95}
KNOWN_COMMANDS = NAV_COMMANDS | {112, 113, 114, 115, 176, 177, 178, 179, 183, 189, 195, 197, 200, 201, 203, 205, 206,
                                 2000, 2001, 2003, 2500, 2501, 3000, 530, 531}
GLOBAL_FRAMES = {0, 3, 5, 6, 10, 11}
FRAMES = GLOBAL_FRAMES | {1, 2, 4, 7, 8, 9, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21}


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


MAX_SPEED = float("inf")


def check_item(where, command, frame, params, problems):
    if command not in KNOWN_COMMANDS:
        problems.append(f"{where}: command {command} is no MAV_CMD this check knows")
    if frame not in FRAMES:
        problems.append(f"{where}: frame {frame} is no MAV_FRAME")
    if command in NAV_COMMANDS and frame in GLOBAL_FRAMES and command not in (20,):
        lat, lon = params[4], params[5]
        if not (isinstance(lat, float) and math.isnan(lat)) and not -90 <= lat <= 90:
            problems.append(f"{where}: latitude {lat} outside -90..90")
        if not (isinstance(lon, float) and math.isnan(lon)) and not -180 <= lon <= 180:
            problems.append(f"{where}: longitude {lon} outside -180..180")
    if command == 178 and not (params[1] == -1 or params[1] > 0):
        problems.append(f"{where}: DO_CHANGE_SPEED speed {params[1]} is neither -1 nor positive")
    if command == 178 and params[1] > MAX_SPEED:
        problems.append(f"{where}: DO_CHANGE_SPEED speed {params[1]} is above the limit {MAX_SPEED}")


def check_plan(path, text, problems):
    try:
        doc = json.loads(text)
    except ValueError as e:
        problems.append(f"{path}: not JSON: {e}")
        return
    if not isinstance(doc, dict):
        problems.append(f"{path}: not a JSON object")
        return
    if doc.get("fileType") != "Plan":
        problems.append(f"{path}: fileType {doc.get('fileType')!r}, expected 'Plan'")
    if not isinstance(doc.get("groundStation"), str):
        problems.append(f"{path}: groundStation is missing or not a string")
    if not is_number(doc.get("version")) or doc["version"] > 1:
        problems.append(f"{path}: version {doc.get('version')!r}: QGroundControl reads Plan files up to version 1")
    for key in ("mission", "geoFence", "rallyPoints"):
        if not isinstance(doc.get(key), dict):
            problems.append(f"{path}: {key} is missing or not an object")
    mission = doc.get("mission")
    if not isinstance(mission, dict):
        return
    if mission.get("version") != 2:
        problems.append(f"{path}: mission.version {mission.get('version')!r}, expected 2")
    home = mission.get("plannedHomePosition")
    if not isinstance(home, list) or len(home) != 3 or not all(is_number(v) for v in home):
        problems.append(f"{path}: plannedHomePosition must be [latitude, longitude, altitude]")
    elif not (-90 <= home[0] <= 90 and -180 <= home[1] <= 180):
        problems.append(f"{path}: plannedHomePosition {home[:2]} is not on the Earth")
    if not is_number(mission.get("firmwareType")):
        problems.append(f"{path}: mission.firmwareType is missing or not a number")
    for key in ("vehicleType", "cruiseSpeed", "hoverSpeed", "globalPlanAltitudeMode"):
        if key in mission and not is_number(mission[key]):
            problems.append(f"{path}: mission.{key} is not a number")
    items = mission.get("items")
    if not isinstance(items, list):
        problems.append(f"{path}: mission.items is missing or not an array")
        return
    jump_ids, jumps = set(), []

    def simple(item, where):
        for key in ("command", "frame"):
            if not is_number(item.get(key)):
                problems.append(f"{where}: {key} is missing or not a number")
                return
        if not isinstance(item.get("autoContinue"), bool):
            problems.append(f"{where}: autoContinue is missing or not a bool")
        params = item.get("params")
        if not isinstance(params, list) or len(params) != 7 or not all(p is None or is_number(p) for p in params):
            problems.append(f"{where}: params must be 7 numbers or nulls")
            return
        values = [float("nan") if p is None else float(p) for p in params]
        if "doJumpId" in item:
            jump_ids.add(item["doJumpId"])
        if item["command"] == 177:
            jumps.append((where, values[0]))
        check_item(where, item["command"], item["frame"], values, problems)

    for i, item in enumerate(items):
        where = f"{path}: mission item {i}"
        if not isinstance(item, dict):
            problems.append(f"{where}: not an object")
            continue
        kind = item.get("type")
        if not isinstance(kind, str):
            problems.append(f"{where}: type is missing or not a string")
        elif kind == "SimpleItem":
            simple(item, where)
        elif kind == "ComplexItem":
            if not isinstance(item.get("complexItemType"), str):
                problems.append(f"{where}: complexItemType is missing or not a string")
            for j, sub in enumerate(item.get("TransectStyleComplexItem", {}).get("Items", [])):
                simple(sub, f"{where} generated item {j}")
        else:
            problems.append(f"{where}: unknown item type {kind!r}")
    for where, target in jumps:
        if target not in jump_ids:
            problems.append(f"{where}: could not find doJumpId {target:g}")


def check_wpl(path, text, problems):
    lines = text.split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    words = lines[0].split(" ") if lines else []
    if len(words) != 3 or words[:2] != ["QGC", "WPL"] or words[2] not in ("110", "120"):
        problems.append(f"{path}:1: the first line must be 'QGC WPL 110'")
        return
    if len(lines) < 2:
        problems.append(f"{path}: no items, not even home")
    for n, line in enumerate(lines[1:], start=2):
        fields = line.rstrip("\r").split("\t")
        where = f"{path}:{n}"
        if len(fields) != 12:
            problems.append(f"{where}: {len(fields)} tab-separated fields, QGroundControl reads 12")
            continue
        try:
            index, current, frame, command = (int(f) for f in fields[:4])
            params = [float(f) for f in fields[4:11]]
            autocontinue = int(fields[11])
        except ValueError as e:
            problems.append(f"{where}: {e}")
            continue
        if index != n - 2:
            problems.append(f"{where}: index {index}, expected {n - 2}")
        if current not in (0, 1) or autocontinue not in (0, 1):
            problems.append(f"{where}: current and autocontinue are 0 or 1")
        if index == 0 and (command != 16 or frame != 0):
            problems.append(f"{where}: item 0 is home, a waypoint (16) in the global frame (0)")
        check_item(where, command, frame, params, problems)


def main(argv):
    global MAX_SPEED
    expect_broken = "--expect-broken" in argv
    files = [a for a in argv if a != "--expect-broken"]
    if "--max-speed" in files:
        k = files.index("--max-speed")
        MAX_SPEED = float(files[k + 1])
        del files[k:k + 2]
    status = 0
    for path in files:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        problems = []
        if text.lstrip().startswith("{"):
            check_plan(path, text, problems)
        else:
            check_wpl(path, text, problems)
        for p in problems:
            print(p)
        if expect_broken and not problems:
            print(f"{path}: accepted, but it is broken")
            status = 1
        elif not expect_broken and problems:
            status = 1
        elif not problems:
            print(f"{path}: follows QGroundControl's and MAVLink's rules")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
