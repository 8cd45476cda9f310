#!/usr/bin/env bash
# Every mission export checked by programs survplan did not write (issue #34): GDAL's ogrinfo reads the GeoJSON and
# the KML; Mapbox's geojsonhint and Placemark's check-geojson check the GeoJSON; xmllint validates the KML against
# OGC's KML 2.2 schema (tests/data/kml22); GeographicLib's CartConvert and GeodSolve and PROJ's cs2cs recompute every
# position, distance and the home's height above mean sea level; tests/oracles/check_mission.py applies
# QGroundControl's and MAVLink's published loading rules to the .plan and .waypoints files (and refuses broken
# ones); and `survplan replay` flies every mission back. Usage: field_oracles_test.sh SURVPLAN WORK
set -uo pipefail
survplan=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
instances=$root/instances
oracles=$here/oracles
py=/usr/bin/python3
rm -rf "$work" && mkdir -p "$work"
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAILED: $*"; }
check() {  # check NAME COMMAND...: the command must succeed
  local name=$1
  shift
  if out=$("$@" 2>&1); then ok; else bad "$name: $out"; fi
}
for tool in ogrinfo xmllint CartConvert GeodSolve cs2cs node; do
  command -v "$tool" > /dev/null || { echo "field_oracles: $tool is missing: run scripts/setup-debian.sh"; exit 1; }
done
[ -d "$oracles/node_modules/@mapbox/geojsonhint" ] || { echo "field_oracles: run scripts/setup-debian.sh (npm packages)"; exit 1; }
export XML_CATALOG_FILES=$here/data/kml22/catalog.xml

# The four cases of the issue's targets: a map, the 2D and 3D text instances placed by --origin, and the 3-depot team.
origin=50.1,14.415,250
"$survplan" solve "$instances/paper22-field.geojson" --delta 2.5 --seed 1 --out "$work/field.json" > /dev/null
"$survplan" solve "$instances/paper22-2d.txt" --delta 2.5 --seed 1 --out "$work/d2.json" > /dev/null
"$survplan" solve "$instances/paper22-3d.txt" --delta 2.5 --seed 1 --out "$work/d3.json" > /dev/null
"$survplan" solve "$instances/paper22-2d-3depots.txt" --depots 22,23,24 --delta 2.5 --seed 1 --out "$work/team.json" > /dev/null
declare -A args=([field]="" [d2]="--origin $origin" [d3]="--origin $origin" [team]="--origin $origin")
declare -A replay_args=([field]="--instance $instances/paper22-field.geojson" [d2]="--instance $instances/paper22-2d.txt --origin 50.1,14.415"
                        [d3]="--instance $instances/paper22-3d.txt --origin 50.1,14.415" [team]="--instance $instances/paper22-2d-3depots.txt --origin 50.1,14.415")
missions=()
for case in field d2 d3 team; do
  for format in plan wpl geojson kml; do
    for firmware in px4 ardupilot; do
      [ "$firmware" = ardupilot ] && [ "$format" != plan ] && [ "$format" != wpl ] && continue
      ext=$format
      [ "$format" = wpl ] && ext=waypoints
      out=$work/$case-$firmware.$ext
      # shellcheck disable=SC2086
      if printed=$("$survplan" export "$work/$case.json" --format "$format" --firmware "$firmware" ${args[$case]} --out "$out" 2>&1); then
        ok
      else
        bad "export $case $format $firmware: $printed"
        continue
      fi
      while read -r line; do
        [[ $line == *"mission of"* ]] || continue
        file=$(sed -E 's/.* waypoints in ([^ ]+) \(TTE.*/\1/' <<< "$line")
        time=$(sed -E 's/.*by survplan replay.s model, ([0-9.]+) s from take-off.*/\1/' <<< "$line")
        missions+=("$case|$format|$firmware|$file|$time")
      done <<< "$printed"
    done
  done
done

for m in "${missions[@]}"; do
  IFS='|' read -r case format firmware file time <<< "$m"
  case $format in
    geojson)
      check "ogrinfo $file" ogrinfo -ro -al -so "$file"
      check "geojsonhint and check-geojson $file" node "$oracles/check_geojson.js" "$file"
      ;;
    kml)
      check "ogrinfo $file" ogrinfo -ro -al -so "$file"
      check "xmllint against OGC KML 2.2 $file" xmllint --nonet --noout --schema "$here/data/kml22/ogckml22.xsd" "$file"
      ;;
    plan | wpl)
      check "QGroundControl's and MAVLink's rules $file" "$py" "$oracles/check_mission.py" --max-speed 5 "$file"
      depots=0
      vehicle=
      if [ "$case" = team ]; then
        vehicle=$(sed -E 's/.*-vehicle([0-9]+)\..*/\1/' <<< "$file")
        depots=$((22 + vehicle))
      fi
      # shellcheck disable=SC2086
      replayed=$("$survplan" replay "$file" ${replay_args[$case]} --depots $depots --delta 2.5 --firmware "$firmware" 2>&1)
      code=$?
      if [ $code -gt 1 ]; then bad "replay $file: $replayed"; continue; fi
      read -r off back <<< "$(sed -nE 's/.*take-off ([0-9.]+) m from the depot .*, landing ([0-9.]+) m from it/\1 \2/p' <<< "$replayed")"
      read -r flown low <<< "$(sed -nE 's/.*flight time ([0-9.]+) s; altitude above home ([0-9.-]+) to .*/\1 \2/p' <<< "$replayed")"
      if $py -c "import sys; o,b,f,l,t=map(float,sys.argv[1:]); sys.exit(not (o<=0.1 and b<=0.1 and l>=2.5 and abs(f-t)<=0.01*t))" \
           "$off" "$back" "$flown" "$low" "$time"; then
        ok
      else
        bad "replay $file: take-off $off m, landing $back m, lowest $low m, $flown s against the printed $time s"
      fi
      ;;
  esac
  # Positions and the home's altitude against GeographicLib's and PROJ's own tools, from the .plan files.
  if [ "$format" = plan ] && [ "$firmware" = px4 ]; then
    anchor="27.5 47"
    h0=250
    sol=$work/$case.json
    [ "$case" = field ] && anchor="0 0" && h0=0
    [ "$case" = team ] && anchor="10 36.5"
    [ "$case" = team ] && anchor=$(awk '!/^#/ && NF {print $1, $2; exit}' "$instances/paper22-2d-3depots.txt")
    if ! rows=$($py "$oracles/positions.py" "$file" "$sol" $anchor $h0 $vehicle 2>&1); then bad "positions $file: $rows"; continue; fi
    read -r _ hlat hlon hh <<< "$(head -1 <<< "$rows")"
    origin_lat=50.1 origin_lon=14.415
    # The local frame is at the depot of row 0 (the origin), east and north on its tangent plane.
    worst=$(tail -n +2 <<< "$rows" | while read -r lat lon h ex ey; do
      read -r x y _ <<< "$(echo "$lat $lon $h" | CartConvert -l $origin_lat $origin_lon $hh)"
      $py -c "import sys; print(max(abs(float(sys.argv[1])-float(sys.argv[3])), abs(float(sys.argv[2])-float(sys.argv[4]))))" "$x" "$y" "$ex" "$ey"
    done | sort -g | tail -1)
    if $py -c "import sys; sys.exit(not float(sys.argv[1]) <= 1e-3)" "${worst:-1}"; then ok; else bad "CartConvert $file: a waypoint ${worst} m off"; fi
    # Home against the depot the file's vehicle flies from (CartConvert), and the take-off and the landing at home
    # (GeodSolve).
    read -r ex ey <<< "$($py -c "
import json
s = json.load(open('$sol'))
r = s['vehicles'][int('${vehicle:-0}')] if 'vehicles' in s else s
print(r['waypoints'][0][0] - float('${anchor% *}'), r['waypoints'][0][1] - float('${anchor#* }'))")"
    read -r x y _ <<< "$(echo "$hlat $hlon $hh" | CartConvert -l $origin_lat $origin_lon $hh)"
    if $py -c "import sys; a=list(map(float,sys.argv[1:])); sys.exit(not max(abs(a[0]-a[2]), abs(a[1]-a[3])) <= 1e-3)" "$x" "$y" "$ex" "$ey"; then
      ok
    else
      bad "CartConvert $file: home at $x, $y m from the origin, its depot at $ex, $ey m"
    fi
    ends=$($py -c "
import json
items = json.load(open('$file'))['mission']['items']
for i in (items[0], items[-1]): print(i['command'], i['params'][4], i['params'][5])")
    while read -r command lat lon; do
      read -r _ _ s12 <<< "$(echo "$hlat $hlon $lat $lon" | GeodSolve -i -p 9)"
      if $py -c "import sys; sys.exit(not float(sys.argv[1]) <= 1e-3)" "$s12"; then ok; else bad "GeodSolve $file: MAV_CMD $command $s12 m from home"; fi
    done <<< "$ends"
    if [ "$h0" != 0 ]; then
      amsl=$(echo "$hlat $hlon $h0" | cs2cs -d 6 EPSG:4979 EPSG:4326+5773 | awk '{print $3}')
      written=$($py -c "import json; print(json.load(open('$file'))['mission']['plannedHomePosition'][2])")
      if $py -c "import sys; sys.exit(not abs(float(sys.argv[1])-float(sys.argv[2]))<=1e-3)" "$amsl" "$written"; then
        ok
      else
        bad "cs2cs $file: home at $written m above mean sea level, PROJ says $amsl"
      fi
    fi
  fi
done

# The checks refuse what their programs refuse: broken copies of a good plan and of a good WPL file.
good=$work/field-px4.plan
goodw=$work/field-px4.waypoints
broken=$work/broken
mkdir -p "$broken"
$py - "$good" "$broken" << 'PYEOF'
import json, sys
good, out = sys.argv[1], sys.argv[2]
base = json.load(open(good))
def write(name, f):
    d = json.loads(json.dumps(base)); f(d); json.dump(d, open(f"{out}/{name}.plan", "w"))
write("filetype", lambda d: d.update(fileType="Mission"))
write("version", lambda d: d.update(version=2))
write("groundstation", lambda d: d.pop("groundStation"))
write("nogeofence", lambda d: d.pop("geoFence"))
write("missionversion", lambda d: d["mission"].update(version=1))
write("home2", lambda d: d["mission"].update(plannedHomePosition=d["mission"]["plannedHomePosition"][:2]))
write("itemtype", lambda d: d["mission"]["items"][1].update(type="Weird"))
write("params6", lambda d: d["mission"]["items"][1].update(params=d["mission"]["items"][1]["params"][:6]))
write("nocommand", lambda d: d["mission"]["items"][1].pop("command"))
write("speed0", lambda d: [i["params"].__setitem__(1, 0) for i in d["mission"]["items"] if i["command"] == 178])
write("jump", lambda d: d["mission"]["items"].append({"autoContinue": True, "command": 177, "doJumpId": 999, "frame": 2, "params": [4242, 1, 0, 0, 0, 0, 0], "type": "SimpleItem"}))
write("fast", lambda d: [i["params"].__setitem__(1, 5.2) for i in d["mission"]["items"] if i["command"] == 178])
write("latitude", lambda d: [i["params"].__setitem__(4, 95.0) for i in d["mission"]["items"] if i["command"] == 16])
PYEOF
sed '1s/.*/QGC WPL 120x/' "$goodw" > "$broken/header.waypoints"
sed '3s/\t1$//' "$goodw" > "$broken/fields.waypoints"
sed '3s/\t/ /g' "$goodw" > "$broken/spaces.waypoints"
awk -F'\t' 'NR == 3 {$1 = 7} {print}' OFS='\t' "$goodw" > "$broken/index.waypoints"
for f in "$broken"/*; do
  if "$py" "$oracles/check_mission.py" --expect-broken --max-speed 5 "$f" > /dev/null; then ok; else bad "check_mission.py accepted the broken $f"; fi
  # survplan's own reader refuses them too, where the break is one of format (not of a parameter's value).
  case $(basename "$f") in speed0.plan | fast.plan | jump.plan | latitude.plan) continue ;; esac
  if "$survplan" replay "$f" --instance "$instances/paper22-field.geojson" --delta 2.5 > /dev/null 2>&1; then
    bad "replay read the broken $f"
  else
    ok
  fi
done
# And the outside validators refuse broken GeoJSON and KML.
sed 's/"FeatureCollection"/"featurecollection"/' "$work/field-px4.geojson" > "$broken/case.geojson"
if node "$oracles/check_geojson.js" "$broken/case.geojson" > /dev/null; then bad "geojsonhint accepted a lower-case type"; else ok; fi
sed 's/relativeToGround/relativeToHome/; s/absolute/relativeToHome/' "$work/field-px4.kml" > "$broken/mode.kml"
if xmllint --nonet --noout --schema "$here/data/kml22/ogckml22.xsd" "$broken/mode.kml" 2> /dev/null; then bad "xmllint accepted altitudeMode relativeToHome"; else ok; fi

echo "field_oracles: ${#missions[@]} missions exported and checked"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
