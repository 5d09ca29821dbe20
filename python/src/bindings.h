#ifndef WALKOPT_PYTHON_SRC_BINDINGS_H_
#define WALKOPT_PYTHON_SRC_BINDINGS_H_

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace walkopt::python {

namespace py = pybind11;

void BindConfig(py::module_& m);
void BindEnv(py::module_& m);
void BindProblems(py::module_& m);
void BindOptimizers(py::module_& m);

// A walking problem's settings (the layout of a study's `problem:` mapping: env, terrain,
// episode, noise, runs, genome) from YAML text (a whole study or individual file is taken
// by its `problem:` mapping) with `overrides` merged in, key by key. Bad YAML is a
// ConfigError naming `source`.
YAML::Node ProblemSettings(const std::string& yaml_text, const std::string& source,
                           const py::dict& overrides);

// Plain Python objects of a YAML node: mappings -> dict, sequences -> list, scalars -> int,
// float, bool, None or str as YAML 1.2's core schema reads them.
py::object YamlToPython(const YAML::Node& node);

// A 1-D float64 array copied from `values`.
py::object ToArray(const std::vector<double>& values);

}  // namespace walkopt::python

#endif  // WALKOPT_PYTHON_SRC_BINDINGS_H_
