// Problems as callables: problem(x, seed) -> EvaluationRecord, the GIL released while it runs.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <thread>

#include "optimizers/rng.h"
#include "problems/registry.h"
#include "problems/sinusoid_gait.h"
#include "problems/torso_attitude.h"
#include "problems/walking_problem.h"
#include "python/src/bindings.h"
#include "study/tasks/task_scheduler.h"

namespace walkopt::python {
namespace {

std::vector<double> Point(const py::handle& x, int dimension) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(x);
  } catch (const py::error_already_set&) {
  }
  if (!a) throw py::type_error("x: expected a sequence of numbers");
  if (a.ndim() != 1 || a.shape(0) != dimension) {
    throw py::value_error("x: expected " + std::to_string(dimension) + " numbers, got shape " +
                          py::str(py::getattr(a, "shape")).cast<std::string>());
  }
  return std::vector<double>(a.data(), a.data() + dimension);
}

EvaluationRecord Evaluate(Problem& p, const py::handle& x, uint64_t seed) {
  const std::vector<double> point = Point(x, p.Dimension());
  py::gil_scoped_release release;
  return p.Evaluate(point, seed);
}

void BindRecords(py::module_& m) {
  py::class_<RunRecord>(m, "RunRecord", "One walking episode (the paper's Table 3 columns)")
      .def_readonly("seed", &RunRecord::seed)
      .def_readonly("duration_s", &RunRecord::duration_s)
      .def_readonly("dx", &RunRecord::dx)
      .def_readonly("dy", &RunRecord::dy)
      .def_readonly("distance", &RunRecord::distance)
      .def_readonly("vx", &RunRecord::vx)
      .def_readonly("fell", &RunRecord::fell)
      .def_readonly("blew_up", &RunRecord::blew_up)
      .def_readonly("end_reason", &RunRecord::end_reason)
      .def_readonly("score", &RunRecord::score)
      .def_readonly("along", &RunRecord::along)  // on a course: metres along its surface
      .def_readonly("completed", &RunRecord::completed)
      // The servos' mechanical work (J; negative work as a magnitude) and the robot's weight (N).
      .def_readonly("work_positive", &RunRecord::work_positive)
      .def_readonly("work_negative", &RunRecord::work_negative)
      .def_readonly("weight", &RunRecord::weight)
      .def("__repr__", [](const RunRecord& r) {
        return "RunRecord(seed=" + std::to_string(r.seed) +
               ", duration_s=" + std::to_string(r.duration_s) + ", dx=" + std::to_string(r.dx) +
               ", score=" + std::to_string(r.score) + ", end_reason='" + r.end_reason + "')";
      });

  py::class_<EvaluationRecord>(m, "EvaluationRecord", "The result of problem(x, seed)")
      .def_readonly("fitness", &EvaluationRecord::fitness)
      .def_readonly("runs", &EvaluationRecord::runs)
      .def_property_readonly("residuals",
                             [](const EvaluationRecord& r) { return ToArray(r.residuals); })
      // Every objective of a multi-objective problem, each in its own sense (fitness is the
      // first); empty for a problem with one objective.
      .def_property_readonly("objectives",
                             [](const EvaluationRecord& r) { return ToArray(r.objectives); })
      .def_readonly("error", &EvaluationRecord::error)
      .def("__repr__", [](const EvaluationRecord& r) {
        return "EvaluationRecord(fitness=" + std::to_string(r.fitness) +
               ", runs=" + std::to_string(r.runs.size()) +
               (r.error.empty() ? "" : ", error='" + r.error + "'") + ")";
      });
}

void BindProblemClasses(py::module_& m) {
  py::class_<Problem>(m, "Problem", "An objective: problem(x, seed=0) -> EvaluationRecord")
      .def("__call__", &Evaluate, py::arg("x"), py::arg("seed") = 0)
      .def(
          "objective",
          [](Problem& p, const py::handle& x, uint64_t seed) {
            return MinimizedObjective(p.sense(), Evaluate(p, x, seed).fitness);
          },
          py::arg("x"), py::arg("seed") = 0,
          "The fitness as the optimizers' minimised objective (maximised fitness negated).")
      .def_property_readonly("name", &Problem::Name)
      .def_property_readonly("dimension", &Problem::Dimension)
      .def_property_readonly("lower", [](const Problem& p) { return ToArray(p.Lower()); })
      .def_property_readonly("upper", [](const Problem& p) { return ToArray(p.Upper()); })
      .def_property_readonly("variable_names", &Problem::VariableNames)
      .def_property_readonly(
          "sense",
          [](const Problem& p) { return p.sense() == Sense::kMaximize ? "maximize" : "minimize"; })
      .def_property_readonly("objective_names", &Problem::ObjectiveNames)
      .def_property_readonly("objective_senses",
                             [](const Problem& p) {
                               std::vector<std::string> senses;
                               for (Sense s : p.ObjectiveSenses()) {
                                 senses.push_back(s == Sense::kMaximize ? "maximize" : "minimize");
                               }
                               return senses;
                             })
      .def_property_readonly("known_optimum", &Problem::KnownOptimum)
      .def_property_readonly("known_minimizer",
                             [](const Problem& p) { return ToArray(p.KnownMinimizer()); });

  py::class_<WalkingProblem, Problem>(m, "WalkingProblemCore")
      .def_property_readonly("runs", &WalkingProblem::runs)
      .def_property_readonly("settings",
                             [](const WalkingProblem& p) { return YamlToPython(p.settings()); })
      .def(
          "run_episode",
          [](WalkingProblem& p, const std::map<std::string, double>& genes, uint64_t seed,
             int run) {
            py::gil_scoped_release release;
            return p.RunEpisode(genes, seed, run);
          },
          py::arg("genes"), py::arg("seed"), py::arg("run") = 0,
          "One episode of a full gene map (every gene by name), as `study replay` runs it; "
          "`run` is its index in an evaluation (the course it walks under terrain per_run).")
      .def("expand", [](const WalkingProblem& p, const std::vector<double>& x) {
        return p.genome().Expand(x);
      });
}

void BindGait(py::module_& m) {
  py::class_<SinusoidGait>(m, "SinusoidGait",
                           "The paper's open-loop gait (problems/sinusoid_gait.h)")
      .def(py::init<const std::map<std::string, double>&, double>(), py::arg("genes"),
           py::arg("control_tick"))
      .def_property_readonly_static("joint_names",
                                    [](const py::object&) { return SinusoidGait::JointNames(); })
      .def("reset", &SinusoidGait::Reset)
      .def(
          "next_targets",
          [](SinusoidGait& g, double yaw, double dy, double pitch, double roll) {
            return ToArray(g.NextTargets(yaw, dy, pitch, roll));
          },
          py::arg("torso_yaw") = 0.0, py::arg("lateral_offset") = 0.0, py::arg("torso_pitch") = 0.0,
          py::arg("torso_roll") = 0.0)
      .def_property_readonly("uses_feedback", &SinusoidGait::uses_feedback);
  m.def(
      "torso_attitude",
      [](const std::vector<double>& observation) {
        const int end = ObservationLayout::kTorsoQuaternion + 4;
        if (static_cast<int>(observation.size()) < end) {
          throw py::value_error("torso_attitude: needs the observation's torso_quaternion");
        }
        const TorsoAttitude a = TorsoAttitudeOf(observation);
        return py::make_tuple(a.yaw, a.pitch, a.roll);
      },
      py::arg("obs"),
      "(yaw, pitch, roll) of the observation's torso quaternion, as the gaits' loops read them");
}

// A problem's clones on worker threads (each owns its Simbody system, built once), evaluating
// a batch with one seed per point; the records do not depend on the thread count.
class BatchEvaluator {
 public:
  BatchEvaluator(const Problem& problem, int threads) {
    if (threads < 0) throw py::value_error("threads: must be >= 0, got " + std::to_string(threads));
    if (threads == 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    for (int t = 0; t < threads; ++t) clones_.push_back(problem.Clone());
  }

  std::vector<EvaluationRecord> Evaluate(const py::sequence& xs,
                                         const std::vector<uint64_t>& seeds) {
    if (static_cast<size_t>(py::len(xs)) != seeds.size()) {
      throw py::value_error("seeds: one per point, got " + std::to_string(seeds.size()) + " for " +
                            std::to_string(py::len(xs)));
    }
    std::vector<std::vector<double>> points;
    for (const auto& x : xs) points.push_back(Point(x, clones_[0]->Dimension()));
    std::vector<EvaluationRecord> records(points.size());
    py::gil_scoped_release release;
    // The study's scheduler: points handed out one at a time as clones come free.
    TaskBatch batch;
    batch.total = static_cast<int64_t>(points.size());
    batch.local_workers = static_cast<int>(clones_.size());
    batch.run_local = [&](int64_t i, int worker) {
      const size_t k = static_cast<size_t>(i);
      records[k] = clones_[static_cast<size_t>(worker)]->Evaluate(points[k], seeds[k]);
    };
    RunTasks(batch);
    return records;
  }

  std::vector<double> Objectives(const py::sequence& xs, const std::vector<uint64_t>& seeds) {
    std::vector<double> out;
    for (const EvaluationRecord& r : Evaluate(xs, seeds)) {
      out.push_back(MinimizedObjective(clones_[0]->sense(), r.fitness));
    }
    return out;
  }

  int threads() const { return static_cast<int>(clones_.size()); }

 private:
  std::vector<std::unique_ptr<Problem>> clones_;
};

void BindBatchEvaluator(py::module_& m) {
  py::class_<BatchEvaluator>(m, "BatchEvaluator",
                             "problem clones on threads: evaluate(xs, seeds) -> records")
      .def(py::init<const Problem&, int>(), py::arg("problem"), py::arg("threads"))
      .def("evaluate", &BatchEvaluator::Evaluate, py::arg("xs"), py::arg("seeds"))
      .def("objectives", &BatchEvaluator::Objectives, py::arg("xs"), py::arg("seeds"))
      .def_property_readonly("threads", &BatchEvaluator::threads);
}

}  // namespace

void BindProblems(py::module_& m) {
  BindBatchEvaluator(m);
  BindRecords(m);
  BindProblemClasses(m);
  BindGait(m);
  m.def("test_problem_names", &TestProblemNames);
  m.def(
      "test_function",
      [](const std::string& name, int dimension, double noise_stddev) {
        return std::unique_ptr<Problem>(MakeTestProblem(name, dimension, noise_stddev));
      },
      py::arg("name"), py::arg("dimension"), py::arg("noise_stddev") = 0.0);
  m.def(
      "walking_problem",
      [](const std::string& yaml_text, const std::string& source, const py::dict& overrides) {
        const YAML::Node settings = ProblemSettings(yaml_text, source, overrides);
        return WalkingProblem::FromConfig(ConfigReader(settings, source));
      },
      py::arg("yaml_text"), py::arg("source"), py::arg("overrides"));
  m.def("derive_seed", &DeriveSeed, py::arg("base"), py::arg("index"),
        "Seed of evaluation `index` of a study with seed `base`.");
}

}  // namespace walkopt::python
