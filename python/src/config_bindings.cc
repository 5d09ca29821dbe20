// YAML <-> Python: env and problem settings go through the project's own YAML readers, so
// every config key the C++ side knows (and its error messages) is available from Python.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "base/config_reader.h"
#include "python/src/bindings.h"

namespace walkopt::python {
namespace {

std::string ShortestDouble(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

// Python value -> YAML node with the scalars written as YAML text, so ConfigReader reads
// them exactly as it reads a file.
YAML::Node PythonToYaml(const py::handle& value, const std::string& path) {
  if (value.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(value)) return YAML::Node(py::str(value).cast<std::string>());
  if (py::isinstance<py::float_>(value)) return YAML::Node(ShortestDouble(value.cast<double>()));
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k)) {
        throw py::type_error(path + ": keys must be strings, got " +
                             py::repr(k).cast<std::string>());
      }
      const std::string key = k.cast<std::string>();
      map[key] = PythonToYaml(v, path.empty() ? key : path + "." + key);
    }
    return map;
  }
  // Numpy scalars and arrays, tuples, lists.
  if (py::hasattr(value, "tolist")) return PythonToYaml(value.attr("tolist")(), path);
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    int i = 0;
    for (const auto& item : value) {
      seq.push_back(PythonToYaml(item, path + "[" + std::to_string(i++) + "]"));
    }
    return seq;
  }
  throw py::type_error(path + ": cannot be given as " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>());
}

// Mappings merge key by key; anything else replaces.
void Merge(YAML::Node base, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsMap() && base[key].IsMap()) {
      Merge(base[key], kv.second);
    } else {
      base[key] = kv.second;
    }
  }
}

py::object ScalarToPython(const YAML::Node& node) {
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return py::str(s);  // quoted: always a string
  if (s == "~" || s == "null" || s == "Null" || s == "NULL" || s.empty()) return py::none();
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  int64_t i = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
  if (ec == std::errc() && p == s.data() + s.size()) return py::int_(i);
  try {
    return py::float_(node.as<double>());
  } catch (const YAML::Exception&) {
    return py::str(s);
  }
}

}  // namespace

py::object YamlToPython(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: {
      py::dict d;
      for (const auto& kv : node) d[py::str(kv.first.as<std::string>())] = YamlToPython(kv.second);
      return d;
    }
    case YAML::NodeType::Sequence: {
      py::list l;
      for (const auto& item : node) l.append(YamlToPython(item));
      return l;
    }
    case YAML::NodeType::Scalar:
      return ScalarToPython(node);
    default:
      return py::none();
  }
}

py::object ToArray(const std::vector<double>& values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

YAML::Node ProblemSettings(const std::string& yaml_text, const std::string& source,
                           const py::dict& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": invalid YAML: " + e.what());
  }
  if (root.IsMap() && root["problem"]) root = root["problem"];
  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw ConfigError(source + ": expected a mapping of settings");
  Merge(root, PythonToYaml(overrides, ""));
  return root;
}

void BindConfig(py::module_& m) {
  m.def(
      "load_yaml",
      [](const std::string& file) {
        YAML::Node node;
        try {
          node = YAML::LoadFile(file);
        } catch (const YAML::BadFile&) {
          throw ConfigError(file + ": cannot read the file");
        } catch (const YAML::Exception& e) {
          throw ConfigError(file + ": invalid YAML: " + e.what());
        }
        return YamlToPython(node);
      },
      py::arg("file"), "A YAML file as plain Python objects (dict, list, int, float, str).");
}

}  // namespace walkopt::python
