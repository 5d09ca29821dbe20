// walkopt._walkopt.Env: the C++ WalkingEnv with numpy in and out and the GIL released while
// Simbody runs. The Gymnasium-facing class (spaces, seeding, render) is walkopt/env.py.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>

#include "env/walking_env.h"
#include "problems/walking_problem.h"
#include "python/src/bindings.h"

namespace walkopt::python {
namespace {

class PyEnv {
 public:
  PyEnv(const std::string& yaml_text, const std::string& source, const py::dict& overrides) {
    const YAML::Node settings = ProblemSettings(yaml_text, source, overrides);
    // The walking problem's reader validates the whole mapping (unknown keys, joint names),
    // so the env accepts exactly what a study's `problem:` accepts.
    const auto problem = WalkingProblem::FromConfig(ConfigReader(settings, source));
    settings_ = problem->settings();
    const EnvConfig config = problem->env_config();
    py::gil_scoped_release release;
    env_ = std::make_unique<WalkingEnv>(config);
  }

  py::object Reset(uint64_t seed, const std::vector<double>& pose) {
    const int n = ActionSize();
    if (!pose.empty() && static_cast<int>(pose.size()) != n) {
      throw py::value_error("options['pose']: expected " + std::to_string(n) +
                            " joint angles, got " + std::to_string(pose.size()));
    }
    std::vector<double> obs;
    {
      py::gil_scoped_release release;
      obs = env_->Reset(seed, pose).observation;
    }
    started_ = true;
    return ToArray(obs);
  }

  py::tuple Step(const py::array_t<double, py::array::c_style | py::array::forcecast>& action) {
    if (!started_) throw std::runtime_error("step: call reset() first");
    const int n = ActionSize();
    if (action.ndim() != 1 || action.shape(0) != n) {
      throw py::value_error("action: expected shape (" + std::to_string(n) + ",), got " +
                            py::str(py::tuple(py::cast(std::vector<py::ssize_t>(
                                        action.shape(), action.shape() + action.ndim()))))
                                .cast<std::string>());
    }
    std::vector<double> targets(action.data(), action.data() + n);
    StepResult r;
    {
      py::gil_scoped_release release;
      r = env_->Step(targets);
    }
    return py::make_tuple(ToArray(r.observation), r.reward, r.terminated, r.truncated,
                          Info(r.info));
  }

  py::dict Info(const StepResult::Info& i) const {
    py::dict d;
    d["time"] = i.time;
    d["ticks"] = i.ticks;
    d["fell"] = i.fell;
    d["blew_up"] = i.blew_up;
    d["end_reason"] = i.end_reason;
    d["score"] = env_->Score();
    d["dx"] = env_->dx();
    d["dy"] = env_->dy();
    return d;
  }

  py::dict CurrentInfo() const { return Info(env_->info()); }
  int ActionSize() const { return static_cast<int>(env_->ActuatedJoints().size()); }
  WalkingEnv& env() { return *env_; }
  const YAML::Node& settings() const { return settings_; }

  py::object TorsoTrajectory() const {
    const auto& samples = env_->torso_trajectory();
    py::array_t<double> a({static_cast<py::ssize_t>(samples.size()), py::ssize_t{4}});
    auto v = a.mutable_unchecked<2>();
    for (size_t i = 0; i < samples.size(); ++i) {
      v(i, 0) = samples[i].t;
      v(i, 1) = samples[i].x;
      v(i, 2) = samples[i].y;
      v(i, 3) = samples[i].z;
    }
    return a;
  }

  // (times (T,), poses (T, bodies, 7)): x, y, z, qw, qx, qy, qz per body.
  py::tuple BodyTrajectory() const {
    const auto& frames = env_->body_trajectory();
    const py::ssize_t bodies = frames.empty() ? 0 : frames[0].poses.size();
    py::array_t<double> t(static_cast<py::ssize_t>(frames.size()));
    py::array_t<double> p({static_cast<py::ssize_t>(frames.size()), bodies, py::ssize_t{7}});
    auto tv = t.mutable_unchecked<1>();
    auto pv = p.mutable_unchecked<3>();
    for (size_t f = 0; f < frames.size(); ++f) {
      tv(f) = frames[f].t;
      for (py::ssize_t b = 0; b < bodies; ++b) {
        for (int k = 0; k < 7; ++k) pv(f, b, k) = frames[f].poses[b][k];
      }
    }
    return py::make_tuple(t, p);
  }

 private:
  std::unique_ptr<WalkingEnv> env_;
  YAML::Node settings_;
  bool started_ = false;
};

}  // namespace

void BindEnv(py::module_& m) {
  py::class_<PyEnv>(m, "Env", "The C++ WalkingEnv; use walkopt.WalkingEnv")
      .def(py::init<const std::string&, const std::string&, const py::dict&>(),
           py::arg("yaml_text"), py::arg("source"), py::arg("overrides"))
      .def("reset", &PyEnv::Reset, py::arg("seed"), py::arg("pose") = std::vector<double>{})
      .def("step", &PyEnv::Step, py::arg("action"))
      .def("info", &PyEnv::CurrentInfo)
      .def("score", [](PyEnv& e) { return e.env().Score(); })
      .def_property_readonly("done", [](PyEnv& e) { return e.env().done(); })
      .def_property_readonly("time", [](PyEnv& e) { return e.env().time(); })
      .def_property_readonly("actuated_joints", [](PyEnv& e) { return e.env().ActuatedJoints(); })
      .def_property_readonly("lower_limits",
                             [](PyEnv& e) { return ToArray(e.env().LowerLimits()); })
      .def_property_readonly("upper_limits",
                             [](PyEnv& e) { return ToArray(e.env().UpperLimits()); })
      .def_property_readonly("observation_size", [](PyEnv& e) { return e.env().ObservationSize(); })
      .def_property_readonly("observation_layout",
                             [](PyEnv& e) {
                               // {block: (offset, size)}, in the observation's order.
                               py::dict layout;
                               for (const ObservationLayout::Block& b : e.env().Layout().blocks()) {
                                 layout[py::str(b.name)] = py::make_tuple(b.offset, b.size);
                               }
                               return layout;
                             })
      .def_property_readonly("observation_names",
                             [](PyEnv& e) { return e.env().ObservationSpace().names; })
      .def_property_readonly("observation_low",
                             [](PyEnv& e) { return ToArray(e.env().ObservationSpace().low); })
      .def_property_readonly("observation_high",
                             [](PyEnv& e) { return ToArray(e.env().ObservationSpace().high); })
      .def_property_readonly("control_tick",
                             [](PyEnv& e) { return e.env().config().episode.control_tick; })
      .def_property_readonly("time_limit",
                             [](PyEnv& e) { return e.env().config().episode.time_limit; })
      .def_property_readonly("settings", [](PyEnv& e) { return YamlToPython(e.settings()); })
      .def("joint_angles", [](PyEnv& e) { return ToArray(e.env().JointAngles()); })
      .def("set_record_bodies", [](PyEnv& e, bool on) { e.env().set_record_bodies(on); })
      .def("body_names", [](PyEnv& e) { return e.env().Facts().body_names; })
      .def("torso_trajectory", &PyEnv::TorsoTrajectory)
      .def("body_trajectory", &PyEnv::BodyTrajectory);
}

}  // namespace walkopt::python
