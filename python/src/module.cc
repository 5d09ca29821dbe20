// The _walkopt extension: the C++ libraries under the pure-Python package walkopt.
#include <pybind11/pybind11.h>

#include "base/config_reader.h"
#include "python/src/bindings.h"

PYBIND11_MODULE(_walkopt, m) {
  namespace py = pybind11;
  m.doc() = "walkopt's C++ libraries (env, problems, optimizers); use the walkopt package";
  // Bad configuration is bad input: a ValueError whose message names the file and key path.
  py::register_exception<walkopt::ConfigError>(m, "ConfigError", PyExc_ValueError);
  walkopt::python::BindConfig(m);
  walkopt::python::BindEnv(m);
  walkopt::python::BindProblems(m);
  walkopt::python::BindOptimizers(m);
}
