// The extension module behind `import stokeslux` (docs/python.md).

#include <pybind11/pybind11.h>

#include "io/input_error.h"
#include "python/bindings.h"
#include "run/checkpoint.h"
#include "run/runner.h"

PYBIND11_MODULE(_stokeslux, m) {
  namespace py = pybind11;
  m.doc() = "stokeslux's engine: scene files, runs and the optics core";
  // Bad input is a ValueError, as Python's own parsers report theirs; its message is the
  // command line's (FILE:LINE:COLUMN: key.path: what is wrong).
  py::register_exception<stokeslux::InputError>(m, "InputError", PyExc_ValueError);
  // A NaN or infinite score is a bug, never a result (its message says how to replay it).
  py::register_exception<stokeslux::NonFiniteScore>(m, "NonFiniteScore", PyExc_RuntimeError);
  m.attr("__version__") = stokeslux::program_version();
  stokeslux::python::bind_scene(m);
  stokeslux::python::bind_optics(m);
}
