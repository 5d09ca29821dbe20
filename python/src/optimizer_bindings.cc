// Every registered optimizer behind pycma's ask/tell (see ask_tell_driver.h). Parameters
// and states cross as JSON text, so their checks and messages are the C++ ones.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>

#include "optimizers/registry.h"
#include "python/src/ask_tell_driver.h"
#include "python/src/bindings.h"

namespace walkopt::python {
namespace {

nlohmann::json ParseJson(const std::string& text, const std::string& what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw py::value_error(what + ": invalid JSON: " + e.what());
  }
}

std::unique_ptr<AskTellDriver> MakeDriver(const std::string& name, const std::vector<double>& lower,
                                          const std::vector<double>& upper, uint64_t seed,
                                          const std::string& params_json,
                                          const std::optional<std::vector<double>>& start,
                                          int64_t max_evaluations, int64_t max_generations,
                                          const std::optional<double>& target) {
  AskTellDriver::Setup setup;
  setup.name = name;
  setup.params = ParseJson(params_json, "params");
  setup.bounds = Bounds{lower, upper};
  setup.seed = seed;
  setup.start = start;
  setup.budget.max_evaluations = max_evaluations;
  setup.budget.max_generations = max_generations;
  setup.budget.target = target;
  try {
    return std::make_unique<AskTellDriver>(std::move(setup));
  } catch (const OptimizerConfigError& e) {
    // The argument it came from: the name, or a keyword parameter.
    throw py::value_error((e.key().empty() ? "name: " : e.key() + ": ") + std::string(e.what()));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("lower/upper: ") + e.what());
  }
}

py::list Ask(AskTellDriver& d, int64_t max_count) {
  std::vector<Vector> xs;
  {
    py::gil_scoped_release release;  // a loop-owning optimizer may still be computing
    xs = d.Ask(max_count);
  }
  py::list out;
  for (const Vector& x : xs) out.append(ToArray(x));
  return out;
}

void Tell(AskTellDriver& d, const std::vector<std::vector<double>>& xs,
          const std::vector<double>& fs) {
  try {
    py::gil_scoped_release release;
    d.Tell(xs, fs);
  } catch (const std::logic_error& e) {
    throw py::value_error(e.what());
  }
}

}  // namespace

void BindOptimizers(py::module_& m) {
  m.def("optimizer_names", &OptimizerNames);
  m.def("is_multi_objective_optimizer", &IsMultiObjectiveOptimizer, py::arg("name"));
  m.def("describe_optimizer", &DescribeOptimizer, py::arg("name"));
  py::class_<AskTellDriver>(m, "AskTell", "A registered optimizer; use walkopt.make_optimizer")
      .def(py::init(&MakeDriver), py::arg("name"), py::arg("lower"), py::arg("upper"),
           py::arg("seed"), py::arg("params_json"), py::arg("start"), py::arg("max_evaluations"),
           py::arg("max_generations"), py::arg("target"))
      .def("ask", &Ask, py::arg("max_count") = std::numeric_limits<int32_t>::max())
      .def("tell", &Tell, py::arg("xs"), py::arg("fs"))
      .def("stop_reason", [](const AskTellDriver& d) { return ToString(d.ShouldStop()); })
      .def("stop_message", &AskTellDriver::StopMessage)
      .def("best_x", [](const AskTellDriver& d) { return ToArray(d.BestX()); })
      .def("best_objective", &AskTellDriver::BestObjective)
      .def_property_readonly("name", &AskTellDriver::name)
      .def_property_readonly("owns_loop", &AskTellDriver::owns_loop)
      .def_property_readonly("evaluations", &AskTellDriver::evaluations)
      .def_property_readonly("generations", &AskTellDriver::generations)
      .def("save_state", [](const AskTellDriver& d) { return d.SaveState().dump(); })
      .def_static(
          "from_state",
          [](const std::string& text) {
            try {
              return AskTellDriver::FromState(ParseJson(text, "state"));
            } catch (const std::invalid_argument& e) {
              throw py::value_error(std::string("state: ") + e.what());
            }
          },
          py::arg("state_json"));
}

}  // namespace walkopt::python
