# End-to-end checks of the survplan command: exit codes 0 ok, 1 infeasible, 2 bad input, and what it prints.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(failures 0)

function(expect name code pattern)
  execute_process(COMMAND ${SURVPLAN} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(all "${out}${err}")
  if(NOT rc EQUAL ${code})
    message(SEND_ERROR "${name}: exit code ${rc}, expected ${code}\n${all}")
  elseif(NOT all MATCHES "${pattern}")
    message(SEND_ERROR "${name}: output does not match '${pattern}':\n${all}")
  else()
    message(STATUS "ok: ${name}")
  endif()
endfunction()

file(WRITE ${WORK}/bad.txt "# depot\n0 0 5\n1 two 5\n")
expect("malformed instance names its line" 2 "bad.txt:3: 'two' is not a number" chain ${WORK}/bad.txt)
file(WRITE ${WORK}/one.txt "0 0 5\n")
expect("one location is too few" 2 "at least 2 are needed" chain ${WORK}/one.txt)
expect("missing file" 2 "cannot open instance file" chain ${WORK}/none.txt)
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
expect("broken solution" 2 "broken.json: limits: missing" evaluate ${WORK}/broken.json)
file(WRITE ${WORK}/bad.csv "t,x,y,z,vx,vy,vz,ax,ay,az\n0,1,2,3,0,0,0,0,0,0\n0.01,1,2,x,0,0,0,0,0,0\n")
expect("broken trajectory" 2 "bad.csv:3: column z is not a finite number" verify ${INSTANCES}/paper22-2d.txt
       ${WORK}/tour.json ${WORK}/bad.csv)

expect("solve" 0 "som-bezier on .*: TTE [0-9.]+ s.*feasible" solve ${INSTANCES}/paper22-2d.txt --delta 2.5
       --seed 3 --param epochs=10 --out ${WORK}/som.json --trajectory ${WORK}/som.csv)
expect("verify solve's output" 0 "feasible \\(0 violations\\)" verify ${INSTANCES}/paper22-2d.txt ${WORK}/som.json
       ${WORK}/som.csv)
expect("unknown solver" 2 "unknown solver 'nope'" solve ${INSTANCES}/paper22-2d.txt --solver nope)
expect("unknown parameter" 2 "unknown parameter 'epoks'" solve ${INSTANCES}/paper22-2d.txt --param epoks=3)
expect("parameter without value" 2 "expected key=value" solve ${INSTANCES}/paper22-2d.txt --param epochs)
expect("negative delta" 2 "" solve ${INSTANCES}/paper22-2d.txt --delta -1)
expect("list parameters" 0 "lio_passes" solve ${INSTANCES}/paper22-2d.txt --list-params)
