// The Python module `survplan` (pybind11): instances, limits, paths, the solver registry with typed parameters,
// solve, evaluate, verify and solution files, the same library the command line runs. Input errors raise
// survplan.InputError, a ValueError, with the command line's message; C++ runs without the GIL. docs/python.md.
#include <pybind11/pybind11.h>

#include "convert.hpp"
#include "survplan/system/error.hpp"

PYBIND11_MODULE(survplan, m) {
  using namespace survplan;
  m.doc() = "Surveillance planning for multi-rotor UAVs: instances, solvers, the common travel time estimate and the "
            "verifier of the survplan C++ library.";
  pybind11::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  python::bind_geometry(m);
  python::bind_solutions(m);
  python::bind_solvers(m);
  python::bind_bounds(m);
  python::bind_team(m);
}
