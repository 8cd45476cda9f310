# End-to-end checks of the survplan command: exit codes 0 ok, 1 infeasible, 2 bad input, and what it prints.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(failures 0)

include(${CMAKE_CURRENT_LIST_DIR}/expect.cmake)

file(WRITE ${WORK}/bad.txt "# depot\n0 0 5\n1 two 5\n")
expect("malformed instance names its line" 2 "bad.txt:3: expected a finite number, got 'two'" chain ${WORK}/bad.txt)
file(WRITE ${WORK}/one.txt "0 0 5\n")
expect("one location is too few" 2 "at least 2 are needed" chain ${WORK}/one.txt)
expect("missing file" 2 "cannot open the instance file" chain ${WORK}/none.txt)
expect("unknown flag" 2 "" chain ${INSTANCES}/paper22-2d.txt --frobnicate)
expect("help" 0 "SOLUTION" evaluate --help)
expect("bad limits" 2 "limit a_horiz must be finite and positive" chain ${INSTANCES}/paper22-2d.txt --limits 5,0,1,1)

expect("chain" 0 "TTE [0-9.]+ s" chain ${INSTANCES}/paper22-2d.txt --out ${WORK}/tour.json)
expect("evaluate" 0 "TTE [0-9.]+ s, length [0-9.]+ m, 22 segments" evaluate ${WORK}/tour.json
       --trajectory ${WORK}/tour.csv)
expect("verify exported" 0 "feasible \\(0 violations\\)" verify ${INSTANCES}/paper22-2d.txt ${WORK}/tour.json)
expect("verify csv" 0 "feasible" verify ${INSTANCES}/paper22-2d.txt ${WORK}/tour.json ${WORK}/tour.csv)
expect("verify 3D instance against a 2D tour" 1 "location 1 at .* from the path" verify
       ${INSTANCES}/paper22-3d.txt ${WORK}/tour.json)
expect("slower limits make it too fast" 1 "horizontal speed exceeds 4 m/s" verify ${INSTANCES}/paper22-2d.txt
       ${WORK}/tour.json ${WORK}/tour.csv --limits 4,2,1,1)
file(WRITE ${WORK}/broken.json "{\"format\": \"survplan-solution/1\", \"solver\": \"x\"}")
expect("broken solution" 2 "broken.json: field 'limits': missing" evaluate ${WORK}/broken.json)
file(WRITE ${WORK}/bad.csv "t,x,y,z,vx,vy,vz,ax,ay,az\n0,1,2,3,0,0,0,0,0,0\n0.01,1,2,x,0,0,0,0,0,0\n")
expect("broken trajectory" 2 "bad.csv:3: column z is not a finite number" verify ${INSTANCES}/paper22-2d.txt
       ${WORK}/tour.json ${WORK}/bad.csv)

expect("solve" 0 "som-bezier on .*: TTE [0-9.]+ s.*feasible" solve ${INSTANCES}/paper22-2d.txt --delta 2.5
       --seed 3 --param epochs=10 --out ${WORK}/som.json --trajectory ${WORK}/som.csv)
expect("verify solve's output" 0 "feasible \\(0 violations\\)" verify ${INSTANCES}/paper22-2d.txt ${WORK}/som.json
       ${WORK}/som.csv)
# Issue #35, finding 11: verify checks every number a solution claims, not only its path and trajectory.
file(READ ${WORK}/som.json som_text)
string(REGEX REPLACE "\"tte_s\": [0-9.e+-]+" "\"tte_s\": 0" liar_text "${som_text}")
file(WRITE ${WORK}/liar.json "${liar_text}")
expect("verify refuses a claimed TTE of 0 s" 1 "tte_s is 0 s but the path flies in [0-9.]+ s" verify
       ${INSTANCES}/paper22-2d.txt ${WORK}/liar.json)
string(REGEX REPLACE "\"length_m\": [0-9.e+-]+" "\"length_m\": 12.5" liar_text "${som_text}")
file(WRITE ${WORK}/liar.json "${liar_text}")
expect("verify refuses a claimed length" 1 "length_m is 12.5 m but the path is" verify ${INSTANCES}/paper22-2d.txt
       ${WORK}/liar.json)
# Issue #35, finding 8: bound --order checks the solution it bounds, and refuses flags that do not apply.
string(REGEX REPLACE "\"sequence\": \\[[^]]*\\]" "\"sequence\": [0, 5, 9]" skip_text "${som_text}")
file(WRITE ${WORK}/skip.json "${skip_text}")
expect("bound --order refuses a sequence that skips locations" 2 "--order .*skip.json: not a feasible tour of this instance .*not a permutation"
       bound ${INSTANCES}/paper22-2d.txt --delta 2.5 --order ${WORK}/skip.json --time-limit 1)
expect("bound --order refuses another instance's tour" 2 "--order .*som.json: not a feasible tour of this instance"
       bound ${INSTANCES}/random50-2d.txt --delta 2.5 --order ${WORK}/som.json --time-limit 1)
expect("bound --order with --flight-time" 2 "--flight-time and --out do not apply" bound ${INSTANCES}/paper22-2d.txt
       --delta 2.5 --order ${WORK}/som.json --flight-time)
expect("bound --node-time without --flight-time" 2 "belong to --flight-time" bound ${INSTANCES}/paper22-2d.txt
       --order ${WORK}/som.json --node-time 2)
expect("solve on a map" 0 "TTE [0-9.]+ s.*feasible" solve ${INSTANCES}/paper22-field.geojson --delta 2.5
       --param epochs=20 --out ${WORK}/field.json)
expect("export a QGroundControl plan" 0 "plan mission of 23 waypoints .*TTE [0-9.]+ s; as px4 flies it, by survplan replay's model, [0-9.]+ s from take-off to landing" export ${WORK}/field.json --format plan
       --out ${WORK}/field.plan)
expect("replay the exported plan" "[01]" "field.plan: flown as px4 flies a mission.*take-off 0.000 m from the depot \\(row 0\\), landing 0.000 m from it.*altitude above home 5.00 to 5.00 m"
       replay ${WORK}/field.plan --instance ${INSTANCES}/paper22-field.geojson --delta 2.5)
expect("export path samples as KML" 0 "kml mission of [0-9]+ waypoints" export ${WORK}/field.json --format kml
       --waypoints samples --step 2 --out ${WORK}/field.kml)
expect("export without an origin" 2 "no geodetic origin .* give --origin" export ${WORK}/som.json --format wpl
       --out ${WORK}/som.waypoints)
# Issue #34, finding 3: a planar tour (lat,lon points on the ground) needs a flight altitude.
file(WRITE ${WORK}/flat.csv "lat,lon\n50.1,14.415\n50.1003,14.4155\n50.1006,14.4149\n")
expect("solve a flat map" 0 "feasible" solve ${WORK}/flat.csv --delta 1 --param epochs=10 --out ${WORK}/flat.json)
expect("a planar tour without a flight altitude" 2 "the tour is planar .* give --altitude H" export ${WORK}/flat.json
       --format wpl --out ${WORK}/flat.waypoints)
expect("a flight altitude too low" 2 "--altitude 1: a flight altitude lies within 2.5..1000 m" export ${WORK}/flat.json
       --format wpl --altitude 1 --out ${WORK}/flat.waypoints)
expect("a planar tour at a flight altitude" 0 "wpl mission" export ${WORK}/flat.json --format wpl --altitude 12
       --out ${WORK}/flat.waypoints)
expect("replay flies it at that altitude" "[01]" "altitude above home 12.00 to 12.00 m" replay ${WORK}/flat.waypoints
       --instance ${WORK}/flat.csv --altitude 12 --delta 1)
# Issue #34, finding 1: --origin places the depot, not the frame's (0, 0).
expect("export with a given origin" 0 "wpl mission" export ${WORK}/som.json --format wpl --origin 50.1,14.415
       --out ${WORK}/som.waypoints)
expect("replay takes off at the depot the origin names" "[01]" "take-off 0.000 m from the depot \\(row 0\\), landing 0.000 m from it.*altitude above home 5.00 to 5.00 m"
       replay ${WORK}/som.waypoints --instance ${INSTANCES}/paper22-2d.txt --origin 50.1,14.415 --delta 2.5)
expect("an origin below the Earth" 2 "--origin: height -1e[+]308 m above the WGS84 ellipsoid is outside" export ${WORK}/som.json
       --format plan --origin 50,14,-1e308 --out ${WORK}/som.plan)
expect("--altitude on a tour with altitudes" 2 "--altitude is for a planar tour" export ${WORK}/field.json --format plan
       --altitude 10 --out ${WORK}/field2.plan)
expect("--origin over a solution's own" 2 "differs from the solution's own origin" export ${WORK}/field.json
       --format plan --origin 50.2,14.415 --out ${WORK}/field2.plan)
expect("--instance naming another instance" 2 "fails verification against" export ${WORK}/som.json --format plan
       --origin 50.1,14.415 --altitude 10 --instance ${INSTANCES}/paper22-3d.txt --out ${WORK}/som.plan)
# Issue #34, finding 4 (and #35, finding 4): no output over an input or over another output, by the file's identity.
file(COPY ${INSTANCES}/paper22-field.geojson DESTINATION ${WORK}/map)
expect("solve the copied map" 0 "feasible" solve ${WORK}/map/paper22-field.geojson --delta 2.5 --param epochs=10
       --out ${WORK}/map/paper22-field.json)
expect("the default GeoJSON output is the input map" 2 "paper22-field.geojson: that is the instance of .* it reads"
       export ${WORK}/map/paper22-field.json --format geojson)
file(COPY ${WORK}/field.json DESTINATION ${WORK}/map)
file(RENAME ${WORK}/map/field.json ${WORK}/map/other.plan)
expect("an output over another solution of the same command" 2 "other.plan: that is the solution it reads"
       export ${WORK}/map/paper22-field.json ${WORK}/map/other.plan --format plan)
file(COPY ${WORK}/field.json DESTINATION ${WORK}/map)
file(RENAME ${WORK}/map/field.json ${WORK}/map/paper22-field.sol)
expect("two outputs of one command on one file" 2 "name the same file .*paper22-field.kml"
       export ${WORK}/map/paper22-field.json ${WORK}/map/paper22-field.sol --format kml)
expect("export setpoints" 0 "setpoints at 25 Hz in enu in .*field.sp.csv \\(TTE [0-9.]+ s\\)" export ${WORK}/field.json
       --format setpoints --rate 25 --frame enu --out ${WORK}/field.sp.csv)
expect("setpoints in an unknown frame" 2 "unknown setpoint frame 'nwu'" export ${WORK}/field.json --format setpoints
       --frame nwu --out ${WORK}/field.sp.csv)
expect("setpoints too fast" 2 "--rate" export ${WORK}/field.json --format setpoints --rate 5000)
expect("a rate without setpoints" 2 "--rate and --frame go with --format setpoints" export ${WORK}/field.json
       --format plan --rate 10)
expect("export to an unknown format" 2 "unknown mission format 'kmz'" export ${WORK}/field.json --format kmz)
expect("an origin off the Earth" 2 "--origin: latitude 95" export ${WORK}/som.json --format plan --origin 95,14)
file(WRITE ${WORK}/nodepot.geojson "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\", \"geometry\": {\"type\": \"Point\", \"coordinates\": [14.4, 50.1]}}, {\"type\": \"Feature\", \"geometry\": {\"type\": \"Point\", \"coordinates\": [14.41, 50.1]}}]}")
expect("a map without a depot" 2 "no feature is the depot" solve ${WORK}/nodepot.geojson)
expect("unknown solver" 2 "unknown solver 'nope'" solve ${INSTANCES}/paper22-2d.txt --solver nope)
expect("unknown parameter" 2 "unknown parameter 'epoks'" solve ${INSTANCES}/paper22-2d.txt --param epoks=3)
expect("parameter without value" 2 "expected key=value" solve ${INSTANCES}/paper22-2d.txt --param epochs)
expect("negative delta names the range" 2 "--delta: expected a number >= 0, got '-1'" solve ${INSTANCES}/paper22-2d.txt --delta -1)
expect("NaN is no number in range" 2 "--scale: expected a number in \\[0.01, 3\\], got 'nan'" chain ${INSTANCES}/paper22-2d.txt --scale nan)
expect("a whole number" 2 "--rounds: expected a whole number in \\[1, 100\\], got '3.5'" refine ${WORK}/none.json --out ${WORK}/r.json --rounds 3.5)
expect("list parameters" 0 "local_passes" solve ${INSTANCES}/paper22-2d.txt --list-params)
# The external solver: survplan's own chain command as the program; its path timed and verified by the harness.
expect("external solver" 0 "external on .*: TTE [0-9.]+ s, length 276.963 m.*feasible" solve
       ${INSTANCES}/paper22-2d.txt --solver external --command "${SURVPLAN} chain {instance} --out {out}"
       --out ${WORK}/external.json)
expect("verify the external solver's output" 0 "feasible \\(0 violations\\)" verify ${INSTANCES}/paper22-2d.txt
       ${WORK}/external.json)
# Of the program's file only the path is needed (docs/python.md): no limits, delta or solver in it.
file(WRITE ${WORK}/two.txt "0 0 5\n8 0 5\n")
file(WRITE ${WORK}/minimal.sh "#!/bin/sh\necho '{\"path\": [{\"kind\": \"line\", \"from\": [0, 0, 5], \"to\": [8, 0, 5]}, {\"kind\": \"line\", \"from\": [8, 0, 5], \"to\": [0, 0, 5]}]}' > \"$1\"\n")
file(CHMOD ${WORK}/minimal.sh PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
expect("an external file with only a path" 0 "external on .*: TTE [0-9.]+ s, length 16.000 m.*feasible" solve
       ${WORK}/two.txt --solver external --command "${WORK}/minimal.sh {out}")
expect("external solver without a command" 2 "the external solver needs a command" solve
       ${INSTANCES}/paper22-2d.txt --solver external)
expect("a command for a built-in solver" 2 "a command is for the external solver only" solve
       ${INSTANCES}/paper22-2d.txt --solver aa --command "true")
expect("external program fails" 1 "exited with status 1" solve ${INSTANCES}/paper22-2d.txt --solver external
       --command "false")
expect("external program writes nothing" 1 "wrote no solution file" solve ${INSTANCES}/paper22-2d.txt
       --solver external --command "true")
expect("external program is killed at the limit" 1 "ran past its time limit .* and was killed" solve
       ${INSTANCES}/paper22-2d.txt --solver external --command "sleep 20" --time-limit 1)

# sweep, merge, summary: bad input is exit 2 naming the file and field; a regression is exit 1.
expect("sweep: missing experiment" 2 "nothing.json: cannot open the experiment file" sweep ${WORK}/nothing.json
       --out ${WORK}/x.csv)
file(WRITE ${WORK}/exp-bad.json "{\"name\": \"x\", \"trials\": 1, \"instances\": [\"${INSTANCES}/paper22-2d.txt\"], \"solvers\": [{\"solver\": \"aa\", \"time_limit_s\": -1}]}")
expect("sweep: bad field" 2 "exp-bad.json: field 'solvers\\[0\\].time_limit_s': expected a positive number" sweep
       ${WORK}/exp-bad.json --out ${WORK}/x.csv)
file(WRITE ${WORK}/exp.json "{\"name\": \"cli\", \"trials\": 2, \"instances\": [\"${INSTANCES}/paper22-2d.txt\"], \"grid\": {\"delta\": [0, 2.5]}, \"solvers\": [\"aa\"]}")
expect("sweep: bad shard" 2 "--shard: need 1 <= K <= N, got '3/2'" sweep ${WORK}/exp.json --out ${WORK}/s.csv
       --shard 3/2)
expect("sweep: list" 0 "cli: 4 trials" sweep ${WORK}/exp.json --list)
expect("sweep" 0 "cli: 4 trials in .*: 4 run now, 0 already there; 0 infeasible, 0 errors" sweep ${WORK}/exp.json
       --out ${WORK}/s.csv --quiet)
expect("sweep: no overwrite" 2 "s.csv: exists; pass --resume" sweep ${WORK}/exp.json --out ${WORK}/s.csv)
expect("sweep: resume" 0 "0 run now, 4 already there" sweep ${WORK}/exp.json --out ${WORK}/s.csv --resume --quiet)
# The environment's errors are bad input naming the path, not "internal error" (issue #24, finding 8).
expect("sweep: --out a device" 2 "--out /dev/null: not a regular file" sweep ${WORK}/exp.json --out /dev/null)
expect("sweep: --out a folder" 2 "--out .*: not a regular file" sweep ${WORK}/exp.json --out ${WORK})
# A copy, so that a regression replaces nothing of the project's.
file(COPY ${INSTANCES}/paper22-2d.txt DESTINATION ${WORK}/own)
file(WRITE ${WORK}/own/exp.json "{\"name\": \"own\", \"trials\": 1, \"instances\": [\"paper22-2d.txt\"], \"solvers\": [\"aa\"]}")
expect("sweep: no log over an instance" 2 "--ompl-log .*: that is the instance it reads" sweep ${WORK}/own/exp.json
       --out ${WORK}/own/s.csv --quiet --ompl-log ${WORK}/own/paper22-2d.txt)
expect("sweep: shard" 0 "2 trials in .* \\(shard 1/2\\): 2 run now" sweep ${WORK}/exp.json --out ${WORK}/s1.csv
       --shard 1/2 --quiet)
expect("merge" 0 "m.csv: 4 rows from 2 files \\(2 duplicates dropped\\)" merge ${WORK}/s.csv ${WORK}/s1.csv
       --out ${WORK}/m.csv)
# Issue #35, finding 10: merge and summary know the experiment's count; a shard's list is the shard's.
expect("merge: every trial there" 0 "4 rows" merge ${WORK}/s.csv ${WORK}/s1.csv --out ${WORK}/m.csv
       --experiment ${WORK}/exp.json)
expect("merge: a shard alone is missing trials" 1 "2 of the 4 trials of .*exp.json are missing" merge ${WORK}/s1.csv
       --out ${WORK}/m1.csv --experiment ${WORK}/exp.json)
expect("summary: a shard alone is missing trials" 1 "2 of the 4 trials of .*exp.json are missing" summary
       ${WORK}/s1.csv --experiment ${WORK}/exp.json)
expect("sweep --list of a shard" 0 "shard 2/2: 2 of 4 trials" sweep ${WORK}/exp.json --list --shard 2/2)
foreach(array "0;0;1;3;1" "4;0;2;3;3" "9;5;2;3;3" "3;1;1;3;3")
  list(GET array 0 id)
  list(GET array 1 min)
  list(GET array 2 step)
  list(GET array 3 count)
  list(GET array 4 shard)
  execute_process(COMMAND env SLURM_ARRAY_TASK_ID=${id} SLURM_ARRAY_TASK_MIN=${min} SLURM_ARRAY_TASK_STEP=${step}
                          SLURM_ARRAY_TASK_COUNT=${count} SURVPLAN=echo
                          bash ${CMAKE_CURRENT_LIST_DIR}/../scripts/slurm/sweep.sbatch e.json ${WORK}/slurm-out
                  OUTPUT_VARIABLE sbatch_out RESULT_VARIABLE sbatch_rc)
  if(NOT sbatch_rc EQUAL 0 OR NOT sbatch_out MATCHES "--shard ${shard}/${count} ")
    message(SEND_ERROR "sweep.sbatch: array id ${id} (min ${min}, step ${step}) is not shard ${shard}/${count}: ${sbatch_out}")
    math(EXPR failures "${failures} + 1")
  else()
    message(STATUS "ok: sweep.sbatch maps array id ${id} to shard ${shard}/${count}")
  endif()
endforeach()
file(READ ${WORK}/s1.csv shard)
string(REPLACE ",ok,true,1" ",ok,true,2" shard "${shard}")
file(WRITE ${WORK}/s1-altered.csv "${shard}")
expect("merge: conflicting rows" 2 "s1-altered.csv:2: the same trial as .*s.csv:[0-9]+ with a different result"
       merge ${WORK}/s.csv ${WORK}/s1-altered.csv --out ${WORK}/m2.csv)
expect("merge: not a results file" 2 "tour.csv:1: the header is not that of a survplan sweep" merge
       ${WORK}/tour.csv --out ${WORK}/m3.csv)
expect("summary" 0 "paper22-2d +aa +5 +2.5 +2/2" summary ${WORK}/m.csv --write-thresholds ${WORK}/t.csv)
expect("summary: own thresholds" 0 "all met" summary ${WORK}/m.csv --thresholds ${WORK}/t.csv --tolerance 0)
file(WRITE ${WORK}/t-strict.csv "instance,config,rho,delta,mean_tte_s\npaper22-2d,aa,5,0,100\n")
expect("summary: regression" 1 "REGRESSION paper22-2d aa rho=5 delta=0: mean TTE [0-9.]+ s is \\+[0-9.]+ %" summary
       ${WORK}/m.csv --thresholds ${WORK}/t-strict.csv)
file(WRITE ${WORK}/t-twice.csv "instance,config,rho,delta,mean_tte_s\npaper22-2d,aa,5,0,100\npaper22-2d,aa,5,0,50\n")
expect("summary: a setting named twice in the thresholds" 2 "t-twice.csv:3: paper22-2d aa rho=5 delta=0 is named again \\(first on line 2\\)"
       summary ${WORK}/m.csv --thresholds ${WORK}/t-twice.csv)
file(WRITE ${WORK}/t-bad.csv "instance,config,rho,delta,mean_tte_s\npaper22-2d,aa,5,0,fast\n")
expect("summary: bad thresholds" 2 "t-bad.csv:2: expected 5 fields ending in a positive mean_tte_s" summary
       ${WORK}/m.csv --thresholds ${WORK}/t-bad.csv)

# Teams (docs/team.md): a 3-depot plan, its file verified and evaluated; bad teams refused.
expect("team solve" 0 "team of 3 on .*mission time [0-9.]+ s .*feasible" solve
       ${INSTANCES}/paper22-2d-3depots.txt --depots 22,23,24 --delta 2.5 --out ${WORK}/team.json
       --trajectory ${WORK}/team.csv)
expect("team verify" 0 "feasible \\(0 violations\\)" verify ${INSTANCES}/paper22-2d-3depots.txt ${WORK}/team.json)
# A team exports one file per vehicle, each starting and ending at its own depot: vehicle 2's at (70, 1), which
# is north 1, east 70 in NED.
expect("a team's setpoints, a file per vehicle" 0 "team.json vehicle 2: setpoints at 50 Hz in ned in .*team.sp-vehicle2.csv"
       export ${WORK}/team.json --format setpoints --out ${WORK}/team.sp.csv)
file(STRINGS ${WORK}/team.sp-vehicle2.csv setpoints LIMIT_COUNT 2)
list(GET setpoints 1 first)
if(NOT EXISTS ${WORK}/team.sp-vehicle0.csv OR NOT EXISTS ${WORK}/team.sp-vehicle1.csv
   OR NOT first MATCHES "^0(\\.0+)?,1(\\.0+)?,70(\\.0+)?,")
  message(SEND_ERROR "a team's setpoints: not one file per vehicle from its own depot: ${first}")
  math(EXPR failures "${failures} + 1")
endif()
expect("a team's missions, a file per vehicle" 0 "team.json vehicle 1: plan mission of [0-9]+ waypoints in .*team-vehicle1.plan"
       export ${WORK}/team.json --format plan --origin 50.1,14.4)
# Issue #34, finding 2: each vehicle's home is its own depot.
expect("replay a team's missions" "[01]" "team-vehicle0.plan: .*take-off 0.000 m from the depot \\(row 22\\).*team-vehicle2.plan: .*take-off 0.000 m from the depot \\(row 24\\).*the team of 3"
       replay ${WORK}/team-vehicle0.plan ${WORK}/team-vehicle1.plan ${WORK}/team-vehicle2.plan
       --instance ${INSTANCES}/paper22-2d-3depots.txt --depots 22,23,24 --origin 50.1,14.4 --delta 2.5)
expect("team evaluate" 0 "mission time [0-9.]+ s, total [0-9.]+ s, .* 3 vehicles" evaluate ${WORK}/team.json
       --out ${WORK}/team-evaluated.json)
expect("team verify against another delta" 1 "beyond its radius" verify ${INSTANCES}/paper22-2d-3depots.txt
       ${WORK}/team.json --delta 0)
expect("team with no vehicle" 2 "vehicles: expected 1 to" solve ${INSTANCES}/paper22-2d.txt --vehicles 0)
expect("team depot out of range" 2 "depot row 99 is beyond" solve ${INSTANCES}/paper22-2d.txt --depots 0,99)
expect("team given twice" 2 "give the team once" solve ${INSTANCES}/paper22-2d.txt --depots 0 --vehicles 2)
expect("team objective" 2 "not an objective" solve ${INSTANCES}/paper22-2d.txt --vehicles 2 --objective fastest)
expect("a team is not traced" 2 "trace: the trace of one solve of one vehicle" solve ${INSTANCES}/paper22-2d.txt --vehicles 2
       --trace ${WORK}/team-trace.csv)
expect("the trace over its instance" 2 "" solve ${INSTANCES}/paper22-2d.txt --trace ${INSTANCES}/paper22-2d.txt)
expect("a trace" 0 "feasible" solve ${INSTANCES}/paper22-2d.txt --solver aa --trace ${WORK}/aa-trace.csv)
file(READ ${WORK}/aa-trace.csv aa_trace)
if(NOT aa_trace MATCHES "^cpu_s,wall_s,tte_s,length_m\n[0-9.e-]+,[0-9.e-]+,116[.]866791087642[0-9]*,425[.]09873393435[0-9]*\n$")
  message(SEND_ERROR "solve --trace: the trace of aa is not one line at its TTE: ${aa_trace}")
  math(EXPR failures "${failures} + 1")
endif()
expect("team nesting" 2 "not a nesting" solve ${INSTANCES}/paper22-2d.txt --vehicles 2 --nesting sometimes)

# Restarts: the best of K seeds, on any number of threads.
expect("restarts" 0 "seed [0-9]+\\): TTE .*feasible.*best of 3 seeds: seed" solve ${INSTANCES}/paper22-2d.txt
       --delta 2.5 --param epochs=10 --restarts 3 --threads 2)
expect("restarts out of range" 2 "restarts" solve ${INSTANCES}/paper22-2d.txt --restarts 0)
expect("restarts for a team" 2 "for one vehicle only" solve ${INSTANCES}/paper22-2d.txt --vehicles 2 --restarts 2)

# Bounds: the close-enough TSP proven, the TTE bound, the best tour as a stop-and-go solution that verifies.
expect("bound of an order" 0 "flight-time lower bound of .*tour.json's order: [0-9.]+ s \\(its TTE [0-9.]+ s"
       bound ${INSTANCES}/paper22-2d.txt --order ${WORK}/tour.json --time-limit 1)
file(WRITE ${WORK}/three.txt "0 0 5\n10 0 5\n10 10 5\n")
expect("bound of an order, its column generation cut to 2 rounds" 0 ", [0-2] rounds, " bound
       ${INSTANCES}/paper22-2d.txt --order ${WORK}/tour.json --time-limit 1 --rounds 2)
expect("--rounds belongs to --order" 2 "--rounds belongs to --order" bound ${INSTANCES}/paper22-2d.txt --rounds 2)
expect("bound of an order names a bad sequence" 2 "not a feasible tour of this instance" bound ${WORK}/three.txt
       --order ${WORK}/tour.json --time-limit 1)
expect("flight-time bound over all orders" 0 "flight-time lower bound [0-9.]+ s \\(fastest tour [0-9.]+ s.*nodes by flight time"
       bound ${WORK}/three.txt --flight-time --time-limit 4 --node-time 0.5 --history ${WORK}/rise.csv)
file(WRITE ${WORK}/two.txt "0 0 5\n10 0 5\n")
expect("flight-time bound proven within --gap" 0 "flight-time lower bound 8\\.[89][0-9]* s \\(fastest tour 8\\.944.*, proven,"
       bound ${WORK}/two.txt --flight-time --gap 0.01 --time-limit 10 --node-time 0.5)
file(READ ${WORK}/rise.csv rise)
if(NOT rise MATCHES "^elapsed_s,lower_s,upper_s,nodes,open\n[0-9.]+,[0-9.]+,")
  message(SEND_ERROR "the flight-time bound's history is not its CSV: ${rise}")
  math(EXPR failures "${failures} + 1")
endif()
expect("flight-time bound refuses another instance's tour" 2 "--tour .*tour.json" bound ${WORK}/three.txt
       --flight-time --tour ${WORK}/tour.json)
expect("a flight-time flag without --flight-time" 2 "belong to --flight-time" bound ${WORK}/three.txt
       --history ${WORK}/rise.csv)
expect("a tour that fits in the battery" 0 "energy [0-9.]+ Wh.*battery: [0-9.]+ Wh of 4.00 Wh usable .*: fits" solve
       ${INSTANCES}/paper22-2d.txt --delta 2.5 --solver stop-and-go --battery 5)
expect("a tour beyond the battery" 1 "battery: [0-9.]+ Wh of 0.50 Wh usable .*: DOES NOT FIT" solve
       ${INSTANCES}/paper22-2d.txt --delta 2.5 --solver stop-and-go --battery 1 --reserve 0.5)
expect("a reserve out of range" 2 "--reserve" solve ${INSTANCES}/paper22-2d.txt --battery 5 --reserve 0.95)
expect("bound proves a published optimum" 0 "lower bound 32.389.*proven.*TTE lower bound" bound
       ${INSTANCES}/cetsp/rotatingDiamonds1.txt --out ${WORK}/bound.json)
expect("bound's tour verifies" 0 "feasible \\(0 violations\\)" verify ${INSTANCES}/cetsp/rotatingDiamonds1.txt
       ${WORK}/bound.json)
expect("bound of points is the ETSP" 0 "lower bound 261.705.*exact Euclidean TSP" bound
       ${INSTANCES}/paper22-2d.txt --delta 0)
expect("bound in 3D also bounds the horizontal projection" 0 "horizontal projection.*vertical 17" bound
       ${INSTANCES}/paper22-3d.txt --delta 2.5 --gap 1e-3 --time-limit 20)  # the sanitizer build is 30x slower
expect("bound's gap out of range" 2 "gap" bound ${INSTANCES}/paper22-2d.txt --gap 2)
expect("bound onto its instance" 2 "INSTANCE" bound ${WORK}/bad.txt --out ${WORK}/bad.txt)
expect("stop-and-go" 0 "stop-and-go on .*length 218.61.*feasible" solve ${INSTANCES}/paper22-2d.txt --solver
       stop-and-go --delta 2.5)
expect("refine keeps the order and is faster" 0 "refine .*: TTE [0-9.]+ s -> [0-9.]+ s \\(-[0-9.]+ %\\)" refine
       ${WORK}/som.json --out ${WORK}/refined.json --instance ${INSTANCES}/paper22-2d.txt --rounds 1)
expect("refined verifies" 0 "feasible \\(0 violations\\)" verify ${INSTANCES}/paper22-2d.txt ${WORK}/refined.json)
expect("refine with its legs' durations freed" 0 "refine .*: TTE [0-9.]+ s -> [0-9.]+ s .* [1-9][0-9]* Ipopt iterations"
       refine ${WORK}/som.json --out ${WORK}/exact.json --instance ${INSTANCES}/paper22-2d.txt --rounds 1 --split 2)
expect("refine with equal pieces only" 0 ", 0 Ipopt iterations" refine ${WORK}/som.json --out ${WORK}/equal.json
       --instance ${INSTANCES}/paper22-2d.txt --rounds 1 --equal-pieces)
expect("refine's split out of range" 2 "--split: expected a whole number in \\[1, 16\\], got '17'" refine
       ${WORK}/som.json --out ${WORK}/r.json --split 17)
expect("refine onto its input" 2 "SOLUTION" refine ${WORK}/som.json --out ${WORK}/som.json)
