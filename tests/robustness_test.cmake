# Every command survives every input (issue "Every command survives every input"): each case below crashed, hung,
# lost data or succeeded silently before; now each is exit 1 or 2 with a message that names what is wrong.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

include(${CMAKE_CURRENT_LIST_DIR}/expect.cmake)

set(paper ${INSTANCES}/paper22-2d.txt)
# 1. Aborts: coordinates and radii of 1e308 and rho = 1e308 (OMPL's assertion, vector::reserve).
file(WRITE ${WORK}/huge.txt "0 0\n1e308 1e308\n-1e308 5\n")
foreach(solver aa lio memetic som-bezier)
  expect("huge coordinates, ${solver}" 2 "huge.txt: location 1 .*beyond \\+-1e\\+06 m" solve ${WORK}/huge.txt --solver ${solver})
endforeach()
file(WRITE ${WORK}/huge-radius.txt "0 0\n10 0 0 1e308\n5 5\n")
expect("huge radius" 2 "radius 1e\\+308 beyond" solve ${WORK}/huge-radius.txt --solver som-dubins)
expect("huge rho" 2 "parameter rho='1e308': expected a number in \\(0, 100000\\]" solve ${paper} --rho 1e308 --solver aa)
# 3. Hangs: a control point at x = 1e308.
expect("a solution to time" 0 "feasible" solve ${paper} --solver aa --out ${WORK}/aa.json)
file(READ ${WORK}/aa.json solution)
string(REGEX REPLACE "\"from\": \\[\n *[-0-9.e]+" "\"from\": [1e308" far "${solution}")
file(WRITE ${WORK}/far.json "${far}")
expect("evaluate a far point" 2 "far.json: field 'path\\[0\\].from': a coordinate beyond" evaluate ${WORK}/far.json)
# 4. Unbounded memory: a 1e6-s trajectory, a time step of 1e-9 s.
string(REGEX REPLACE "\"from\": \\[\n *[-0-9.e]+" "\"from\": [900000" long "${solution}")
file(WRITE ${WORK}/long.json "${long}")
expect("verify a 1e6-m gap quickly" 1 "gap of" verify ${paper} ${WORK}/long.json)
expect("a tiny time step" 2 "would have .* states, more than the 10000000" evaluate ${WORK}/aa.json --out ${WORK}/aa2.json
       --trajectory ${WORK}/t.csv --dt 1e-9)
# 5. Silent success.
expect("tolerance nan" 2 "--tolerance: expected a finite non-negative number" summary ${WORK}/none.csv --tolerance nan)
string(ASCII 1 2 3 4 5 6 7 8 200 201 202 binary)
file(WRITE ${WORK}/binary.csv "${binary}${binary}${binary}")
expect("a binary file" 2 "binary.csv: no header line" summary ${WORK}/binary.csv)
# 6. Overwrites: an output that is an input or another output.
configure_file(${paper} ${WORK}/inst.txt COPYONLY)
expect("--out is the instance" 2 "--out .*inst.txt: that is the INSTANCE it reads" solve ${WORK}/inst.txt --out ${WORK}/inst.txt)
file(READ ${WORK}/inst.txt kept)
file(READ ${paper} original)
if(NOT kept STREQUAL original)
  message(SEND_ERROR "--out is the instance: the instance was changed")
endif()
expect("--out is --trajectory" 2 "--out and --trajectory name the same file" solve ${paper} --out ${WORK}/a.json
       --trajectory ${WORK}/a.json)
expect("evaluate --out elsewhere" 0 "written to .*aa3.json" evaluate ${WORK}/aa.json --out ${WORK}/aa3.json)
# 8. Exit 3 where the input is at fault: a JSON number out of range.
string(REPLACE "\"delta\": 0" "\"delta\": 1e400" overflow "${solution}")
file(WRITE ${WORK}/overflow.json "${overflow}")
expect("a JSON number overflow" 2 "overflow.json: not valid JSON: .*number overflow" evaluate ${WORK}/overflow.json)
# 10. Smaller ones.
file(WRITE ${WORK}/collinear.txt "0 0 5\n1 0 5\n2 0 5\n1 0 5\n")
# The curve reverses at (2, 0): the profile stops there, so the tour takes at least two 2-m rest-to-rest legs
# (2 s each at 2 m/s^2). It once came out 2.92 s and infeasible: the cusp was located only to 1e-10 in u.
expect("chain of a 180-degree turn" 0 "TTE 4\\.[0-9]+ s.*feasible" chain ${WORK}/collinear.txt)
file(WRITE ${WORK}/same.txt "0 0\n0 0\n0 0\n")
expect("all at the depot" 1 "every location is within its radius of the depot: there is no tour to fly" solve ${WORK}/same.txt --solver lio)
expect("seed -1" 2 "--seed: expected a whole number in \\[0, 18446744073709551615\\], got '-1'" solve ${paper} --seed -1)
expect("a directory as instance" 2 "is a directory; expected the instance file" solve ${WORK})
expect("--rho and --param rho" 2 "give the turning radius once" solve ${paper} --solver aa --rho 5 --param rho=6)
file(WRITE ${WORK}/abc.json "{\"name\": \"x\", \"trials\": 1, \"instances\": [\"${paper}\"], \"solvers\": [{\"solver\": \"som-bezier\", \"params\": {\"epochs\": \"abc\"}}]}")
expect("a bad parameter in an experiment" 2 "field 'solvers\\[0\\].params': som-bezier: parameter epochs='abc'" sweep
       ${WORK}/abc.json --out ${WORK}/abc.csv)
if(EXISTS ${WORK}/abc.csv)
  message(SEND_ERROR "a bad parameter in an experiment: a results file was started")
endif()
