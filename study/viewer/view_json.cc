// `study view`: the recording's compact JSON encoding and its inverse.
#include <cmath>
#include <fstream>
#include <sstream>

#include "base/config_reader.h"
#include "problems/record_json.h"
#include "study/viewer/view.h"

namespace walkopt {
namespace {

using nlohmann::json;

constexpr int kFormatVersion = 1;
// Poses are stored as integers of this unit: 0.1 mm for positions, 1e-4 for quaternion
// components. Tenths of a millimetre keep a foot's ~1 mm sink into the ground visible.
constexpr double kPoseScale = 1e4;
constexpr double kModelScale = 1e5;  // geometry: 10 micrometre steps, plain decimals

double Round(double v, double scale) { return std::round(v * scale) / scale; }

template <size_t N>
json Rounded(const std::array<double, N>& v) {
  json a = json::array();
  for (double x : v) a.push_back(Round(x, kModelScale));
  return a;
}

json ModelJson(const ModelGeometry& m) {
  json j;
  j["bodies"] = m.bodies;
  j["boxes"] = json::array();
  for (const auto& b : m.boxes) {
    j["boxes"].push_back({{"body", b.body},
                          {"link", b.link},
                          {"center", Rounded(b.center)},
                          {"quaternion", Rounded(b.quaternion)},
                          {"size", Rounded(b.size)}});
  }
  j["segments"] = json::array();
  for (const auto& s : m.segments) {
    j["segments"].push_back({{"body", s.body}, {"from", Rounded(s.from)}, {"to", Rounded(s.to)}});
  }
  j["spheres"] = json::array();
  for (const auto& s : m.spheres) {
    j["spheres"].push_back({{"body", s.body},
                            {"center", Rounded(s.center)},
                            {"radius", Round(s.radius, kModelScale)},
                            {"foot", s.foot}});
  }
  return j;
}

// Frame-major (frame, body, x y z qw qx qy qz), each integer the difference from the same
// channel one frame earlier: a walking body moves a few hundred units per tick at most.
json PosesJson(const std::vector<BodyPoses>& frames) {
  json out = json::array();
  std::vector<long long> last;
  for (const BodyPoses& f : frames) {
    size_t k = 0;
    for (const auto& pose : f.poses) {
      for (double v : pose) {
        const long long q = std::llround(v * kPoseScale);
        if (k >= last.size()) last.push_back(0);
        out.push_back(q - last[k]);
        last[k++] = q;
      }
    }
  }
  return out;
}

// Per contact sphere, the frames at which it starts or stops touching (it starts free).
json ContactsJson(const std::vector<BodyPoses>& frames, size_t spheres) {
  json out = json::array();
  for (size_t s = 0; s < spheres; ++s) {
    json flips = json::array();
    bool on = false;
    for (size_t f = 0; f < frames.size(); ++f) {
      const bool now = s < frames[f].contacts.size() && frames[f].contacts[s];
      if (now != on) flips.push_back(f);
      on = now;
    }
    out.push_back(std::move(flips));
  }
  return out;
}

// The run as the viewer's table shows it: its one JSON form (problems/record_json.h) without
// the seed (the episode has it, as text) and the distance; a course run's fields for a course.
json RunRecordJson(const RunRecord& r) {
  std::vector<std::string> keys = {"duration_s", "dx",      "dy",    "vx",
                                   "fell",       "blew_up", "score", "end_reason"};
  if (IsCourseRun(r)) keys.insert(keys.end(), {"along", "completed"});
  return RunJson(r, keys);
}

}  // namespace

json ViewJson(const std::vector<ViewEpisode>& episodes) {
  json models = json::array();
  json list = json::array();
  for (const ViewEpisode& e : episodes) {
    // Episodes of one robot share its model; --compare of two robots keeps two.
    const json model = ModelJson(e.model);
    size_t index = 0;
    while (index < models.size() && models[index] != model) ++index;
    if (index == models.size()) models.push_back(model);
    json j;
    j["label"] = e.label;
    j["individual"] = e.individual;
    j["seed"] = std::to_string(e.seed);  // 64 bits: a JavaScript number would round it
    j["control_tick"] = e.control_tick;
    j["terrain"] = {{"type", e.terrain.type},
                    {"ramp_angle_deg", e.terrain.ramp_angle_deg},
                    {"ramp_start_x", e.terrain.ramp_start_x}};
    if (!e.terrain.profile.empty()) j["terrain"]["profile"] = e.terrain.profile;
    j["run"] = RunRecordJson(e.run);
    j["model"] = index;
    j["frames"] = e.frames.size();
    j["poses"] = PosesJson(e.frames);
    j["contacts"] = ContactsJson(e.frames, e.model.spheres.size());
    list.push_back(std::move(j));
  }
  return {{"format", "walkopt-view"},
          {"version", kFormatVersion},
          {"pose_scale", kPoseScale},
          {"models", std::move(models)},
          {"episodes", std::move(list)}};
}

namespace {

std::string Join(const std::string& path, const char* key) {
  return path.empty() ? key : path + "." + key;
}

// Reading a recording: every error names the file and the key path.
class Reader {
 public:
  explicit Reader(std::string where) : where_(std::move(where)) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw ConfigError(where_ + ": " + path + ": " + what);
  }
  const json& Field(const json& obj, const std::string& path, const char* key) const {
    if (!obj.is_object()) Fail(path, "expected a mapping");
    auto it = obj.find(key);
    if (it == obj.end()) Fail(Join(path, key), "missing");
    return *it;
  }
  double Number(const json& obj, const std::string& path, const char* key) const {
    const json& v = Field(obj, path, key);
    if (!v.is_number()) Fail(Join(path, key), "expected a number");
    return v.get<double>();
  }
  long long Integer(const json& v, const std::string& path) const {
    if (!v.is_number_integer()) Fail(path, "expected an integer");
    return v.get<long long>();
  }
  std::string String(const json& obj, const std::string& path, const char* key) const {
    const json& v = Field(obj, path, key);
    if (!v.is_string()) Fail(Join(path, key), "expected a string");
    return v.get<std::string>();
  }
  const json& Array(const json& obj, const std::string& path, const char* key) const {
    const json& v = Field(obj, path, key);
    if (!v.is_array()) Fail(Join(path, key), "expected a list");
    return v;
  }
  template <size_t N>
  std::array<double, N> Vector(const json& obj, const std::string& path, const char* key) const {
    const json& v = Array(obj, path, key);
    if (v.size() != N) Fail(Join(path, key), "expected " + std::to_string(N) + " numbers");
    std::array<double, N> out{};
    for (size_t i = 0; i < N; ++i) {
      if (!v[i].is_number()) Fail(Join(path, key), "expected numbers");
      out[i] = v[i].get<double>();
    }
    return out;
  }
  int Body(const json& obj, const std::string& path, size_t bodies) const {
    const long long b = Integer(Field(obj, path, "body"), path + ".body");
    if (b < 0 || b >= static_cast<long long>(bodies)) Fail(path + ".body", "no such body");
    return static_cast<int>(b);
  }

 private:
  std::string where_;
};

ModelGeometry ParseModel(const Reader& in, const json& j, const std::string& path) {
  ModelGeometry m;
  for (const json& b : in.Array(j, path, "bodies")) {
    if (!b.is_string()) in.Fail(path + ".bodies", "expected names");
    m.bodies.push_back(b.get<std::string>());
  }
  const json& boxes = in.Array(j, path, "boxes");
  for (size_t i = 0; i < boxes.size(); ++i) {
    const std::string p = path + ".boxes[" + std::to_string(i) + "]";
    m.boxes.push_back({in.Body(boxes[i], p, m.bodies.size()), in.String(boxes[i], p, "link"),
                       in.Vector<3>(boxes[i], p, "center"), in.Vector<4>(boxes[i], p, "quaternion"),
                       in.Vector<3>(boxes[i], p, "size")});
  }
  const json& segments = in.Array(j, path, "segments");
  for (size_t i = 0; i < segments.size(); ++i) {
    const std::string p = path + ".segments[" + std::to_string(i) + "]";
    m.segments.push_back({in.Body(segments[i], p, m.bodies.size()),
                          in.Vector<3>(segments[i], p, "from"),
                          in.Vector<3>(segments[i], p, "to")});
  }
  const json& spheres = in.Array(j, path, "spheres");
  for (size_t i = 0; i < spheres.size(); ++i) {
    const std::string p = path + ".spheres[" + std::to_string(i) + "]";
    m.spheres.push_back(
        {in.Body(spheres[i], p, m.bodies.size()), in.Vector<3>(spheres[i], p, "center"),
         in.Number(spheres[i], p, "radius"),
         static_cast<int>(in.Integer(in.Field(spheres[i], p, "foot"), p + ".foot"))});
  }
  return m;
}

void ParseFrames(const Reader& in, const json& j, const std::string& path, double pose_scale,
                 ViewEpisode& e) {
  const long long frames = in.Integer(in.Field(j, path, "frames"), path + ".frames");
  const json& poses = in.Array(j, path, "poses");
  const size_t width = 7 * e.model.bodies.size();
  if (frames < 1) in.Fail(path + ".frames", "must be >= 1");
  if (poses.size() != static_cast<size_t>(frames) * width) {
    in.Fail(path + ".poses", "expected frames x bodies x 7 = " + std::to_string(frames * width) +
                                 " numbers, got " + std::to_string(poses.size()));
  }
  std::vector<long long> value(width, 0);
  e.frames.resize(static_cast<size_t>(frames));
  for (size_t f = 0; f < e.frames.size(); ++f) {
    BodyPoses& out = e.frames[f];
    out.t = static_cast<double>(f) * e.control_tick;
    out.poses.resize(e.model.bodies.size());
    out.contacts.assign(e.model.spheres.size(), 0);
    for (size_t k = 0; k < width; ++k) {
      value[k] += in.Integer(poses[f * width + k], path + ".poses");
      out.poses[k / 7][k % 7] = static_cast<double>(value[k]) / pose_scale;
    }
  }
  const json& contacts = in.Array(j, path, "contacts");
  if (contacts.size() != e.model.spheres.size()) {
    in.Fail(path + ".contacts", "expected one list per contact sphere");
  }
  for (size_t s = 0; s < contacts.size(); ++s) {
    const std::string p = path + ".contacts[" + std::to_string(s) + "]";
    if (!contacts[s].is_array()) in.Fail(p, "expected a list of frames");
    long long from = -1;
    bool on = false;
    for (const json& flip : contacts[s]) {
      const long long f = in.Integer(flip, p);
      if (f <= from || f >= frames) in.Fail(p, "frames must rise within the recording");
      for (long long g = std::max(0LL, from); g < f; ++g) e.frames[g].contacts[s] = on;
      from = f;
      on = !on;
    }
    for (long long g = std::max(0LL, from); g < frames; ++g) e.frames[g].contacts[s] = on;
  }
}

// The optional profile of a course: [[x, z], ...] with x increasing.
void ParseProfile(const Reader& in, const json& terrain, const std::string& path, ViewTerrain& t) {
  if (!terrain.contains("profile")) return;
  const json& list = in.Array(terrain, path, "profile");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string p = path + ".profile[" + std::to_string(i) + "]";
    if (!list[i].is_array() || list[i].size() != 2 || !list[i][0].is_number() ||
        !list[i][1].is_number()) {
      in.Fail(p, "expected [x, z]");
    }
    const std::array<double, 2> v = {list[i][0].get<double>(), list[i][1].get<double>()};
    if (!t.profile.empty() && !(v[0] > t.profile.back()[0])) in.Fail(p, "x must increase");
    t.profile.push_back(v);
  }
}

ViewEpisode ParseEpisode(const Reader& in, const json& j, const std::string& path,
                         const std::vector<ModelGeometry>& models, double pose_scale) {
  ViewEpisode e;
  e.label = in.String(j, path, "label");
  e.individual = in.String(j, path, "individual");
  const std::string seed = in.String(j, path, "seed");
  try {
    size_t used = 0;
    e.seed = std::stoull(seed, &used);
    if (used != seed.size()) throw std::invalid_argument(seed);
  } catch (const std::exception&) {
    in.Fail(path + ".seed", "expected an unsigned integer, got '" + seed + "'");
  }
  e.control_tick = in.Number(j, path, "control_tick");
  if (!(e.control_tick > 0)) in.Fail(path + ".control_tick", "must be > 0");
  const json& terrain = in.Field(j, path, "terrain");
  e.terrain.type = in.String(terrain, path + ".terrain", "type");
  if (e.terrain.type != "flat" && e.terrain.type != "ramp" && e.terrain.type != "course") {
    in.Fail(path + ".terrain.type", "expected flat, ramp or course, got '" + e.terrain.type + "'");
  }
  e.terrain.ramp_angle_deg = in.Number(terrain, path + ".terrain", "ramp_angle_deg");
  e.terrain.ramp_start_x = in.Number(terrain, path + ".terrain", "ramp_start_x");
  ParseProfile(in, terrain, path + ".terrain", e.terrain);
  const json& run = in.Field(j, path, "run");
  try {
    e.run = run.get<RunRecord>();
  } catch (const RecordJsonError& error) {
    in.Fail(error.key().empty() ? path + ".run" : path + ".run." + error.key(), error.problem());
  }
  e.run.seed = e.seed;
  const long long model = in.Integer(in.Field(j, path, "model"), path + ".model");
  if (model < 0 || model >= static_cast<long long>(models.size())) {
    in.Fail(path + ".model", "no such model");
  }
  e.model = models[static_cast<size_t>(model)];
  ParseFrames(in, j, path, pose_scale, e);
  return e;
}

}  // namespace

std::vector<ViewEpisode> ParseViewJson(const json& data, const std::string& where) {
  const Reader in(where);
  if (!data.is_object() || data.value("format", "") != "walkopt-view") {
    in.Fail("format", "not a walkopt view recording");
  }
  if (in.Integer(in.Field(data, "", "version"), "version") != kFormatVersion) {
    in.Fail("version", "expected " + std::to_string(kFormatVersion));
  }
  const double pose_scale = in.Number(data, "", "pose_scale");
  if (!(pose_scale > 0)) in.Fail("pose_scale", "must be > 0");
  std::vector<ModelGeometry> models;
  const json& model_list = in.Array(data, "", "models");
  for (size_t i = 0; i < model_list.size(); ++i) {
    models.push_back(ParseModel(in, model_list[i], "models[" + std::to_string(i) + "]"));
  }
  std::vector<ViewEpisode> episodes;
  const json& list = in.Array(data, "", "episodes");
  for (size_t i = 0; i < list.size(); ++i) {
    episodes.push_back(
        ParseEpisode(in, list[i], "episodes[" + std::to_string(i) + "]", models, pose_scale));
  }
  if (episodes.empty()) in.Fail("episodes", "no episode");
  return episodes;
}

std::vector<ViewEpisode> LoadViewJson(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file + ": cannot read the recording");
  json data;
  try {
    data = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ConfigError(file + ": not JSON (byte " + std::to_string(e.byte) + ")");
  }
  return ParseViewJson(data, file);
}

}  // namespace walkopt
