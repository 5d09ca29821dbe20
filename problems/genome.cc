#include "problems/genome.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "problems/gait_library.h"

namespace walkopt {
namespace {

GeneSpec Free(const std::string& name, double lower, double upper, const std::string& what) {
  return GeneSpec{name, lower, upper, std::nullopt, what};
}

GeneSpec Fixed(const std::string& name, double value, const std::string& what) {
  return GeneSpec{name, value, value, value, what};
}

std::string Num(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

std::vector<std::string> Names(const std::vector<GeneSpec>& genes) {
  std::vector<std::string> names;
  for (const auto& g : genes) names.push_back(g.name);
  return names;
}

// Applies one `genome:` entry (a mapping) to the gene it names.
void ApplyEntry(const ConfigReader& entry, std::vector<GeneSpec>& genes,
                std::map<std::string, std::string>& seen) {
  for (const char* key : {"lower", "upper", "fixed", "description"}) entry.Allow(key);
  const std::string name = entry.RequireString("name");
  GeneSpec* gene = nullptr;
  for (auto& g : genes) {
    if (g.name == name) gene = &g;
  }
  if (gene == nullptr) {
    const std::string suggestion = SuggestKey(name, Names(genes));
    entry.Fail("name", "unknown gene '" + name + "'" +
                           (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
  }
  if (seen.count(name)) {
    entry.Fail("name", "gene '" + name + "' is already set by " + seen[name]);
  }
  seen[name] = entry.path();

  const bool has_lower = entry.Has("lower");
  const bool has_upper = entry.Has("upper");
  if (entry.Has("fixed")) {
    if (has_lower || has_upper) {
      entry.Fail(has_lower ? "lower" : "upper", "a gene takes either 'fixed' or bounds, not both");
    }
    const double v = entry.GetDouble("fixed", 0);
    gene->fixed = v;
    gene->lower = gene->upper = v;
  } else if (has_lower || has_upper) {
    // A fixed gene has no bounds of its own to keep, so freeing it needs both.
    if (gene->fixed && !(has_lower && has_upper)) {
      entry.Fail(has_lower ? "upper" : "lower",
                 "freeing fixed gene '" + name + "' needs both lower and upper");
    }
    const double lower = entry.GetDouble("lower", gene->lower);
    const double upper = entry.GetDouble("upper", gene->upper);
    if (lower > upper) {
      entry.Fail(has_lower ? "lower" : "upper",
                 "lower bound " + Num(lower) + " is above upper bound " + Num(upper));
    }
    gene->fixed.reset();
    gene->lower = lower;
    gene->upper = upper;
  }
  gene->description = entry.GetString("description", gene->description);
  entry.CheckNoUnknownKeys();
}

}  // namespace

GenomeSpec GenomeSpec::PaperDefault() {
  GenomeSpec spec;
  // The 10 free genes in the authors' order, with the bounds of their code
  // (docs/facts/implementation-facts.md; the paper's Table 1 has A's upper bound as +0.2, a sign
  // typo).
  spec.genes_ = {
      Free("T", 200, 600, "gait period (ms)"),
      Free("A", -1.0, -0.2, "hip pitch amplitude, first half-cycle (rad)"),
      Free("B", -0.4, 0.0, "hip pitch amplitude, second half-cycle (rad)"),
      Free("Oc", -0.5, 0.0, "hip pitch neutral angle (rad)"),
      Free("C", 0.2, 3.1, "knee pitch amplitude, first half-cycle (rad)"),
      Free("Oj", 0.0, 2.0, "knee pitch neutral angle (rad)"),
      Free("tj", 0.0, 0.5, "knee pitch phase (cycles)"),
      Free("Dp", 0.0, 1.0, "shoulder pitch amplitude, first half-cycle (rad)"),
      Free("Dn", 0.0, 1.0, "shoulder pitch amplitude, second half-cycle (rad)"),
      Free("E", 0.0, 0.5, "hip roll amplitude, first half-cycle (rad); right leg uses -E"),
      Fixed("th", 0.0, "hip pitch phase (cycles)"),
      Fixed("Os", 1.57, "shoulder pitch neutral angle (rad): arms down"),
      // Paper Table 1 prints 0.5 ("opposing phase to the leg"); the authors' code used 0.
      // Their V-REP NAO must use Aldebaran's joint signs, as the URDF does (Os = 1.57 is arms
      // down, knee Oj >= 0 is flexion; HipPitch and ShoulderPitch positive = backward).
      // A < 0 while Dp, Dn >= 0, so phase 0 already swings each arm against its same-side
      // leg; 0.5 would swing it with that leg.
      Fixed("ts", 0.0,
            "shoulder pitch phase (cycles); the authors' code used 0 (paper Table 1 prints 0.5): "
            "with A < 0 and Dp, Dn >= 0, phase 0 puts each arm in anti-phase with its "
            "same-side leg in the URDF/V-REP sign convention, 0.5 would put it in phase"),
      Fixed("Or", 0.0, "hip roll neutral angle (rad)"),
      Fixed("Cb", 0.0, "knee pitch amplitude, second half-cycle (rad)"),
      Fixed("Eb", 0.0, "hip roll amplitude, second half-cycle (rad)"),
      // Beyond the paper (whose gait is open loop): steering by step length.
      Fixed("Ky", 0.0,
            "heading feedback gain: hip pitch amplitudes x (1 + Ky yaw) left, (1 - Ky yaw) "
            "right, yaw = torso yaw (rad); 0 = the paper's open-loop gait"),
      Fixed("Kl", 0.0,
            "lateral gain of the heading loop (rad per m): it steers on yaw + Kl dy, dy the "
            "torso's sideways offset from the start, so the robot turns back to its line"),
      // Beyond the paper: a balance loop on the torso's pitch through the ankles.
      Fixed("Kp", 0.0,
            "pitch feedback gain: both ankle pitch targets + Kp (pitch - Pr), pitch = torso "
            "pitch (rad, > 0 forward) filtered over a gait cycle; 0 = no pitch loop"),
      Fixed("Pr", 0.0, "reference torso pitch of the pitch loop (rad)"),
      Fixed("Kd", 0.0,
            "pitch rate gain: the ankle correction + Kd x the torso pitch's rate (rad/s), "
            "low-passed over 25 ms; 0 = none"),
      Fixed("Kr", 0.0,
            "roll rate gain: both ankle roll targets + Kr x the torso roll's rate (rad/s, > 0 "
            "leaning right), low-passed over 25 ms, within +-0.1 rad; 0 = none"),
      // Beyond the paper (whose ankles only keep the feet parallel to the torso): an ankle
      // pitch sinusoid added to that compensation.
      Fixed("Oa", 0.0, "ankle pitch offset added to the foot-parallel angle (rad; > 0 toes down)"),
      Fixed("F", 0.0, "ankle pitch amplitude, first half-cycle (rad)"),
      Fixed("Fb", 0.0, "ankle pitch amplitude, second half-cycle (rad)"),
      Fixed("ta", 0.0, "ankle pitch phase (cycles)"),
  };
  return spec;
}

GenomeSpec GenomeSpec::FromConfig(const ConfigReader& parent, const std::string& key) {
  return FromConfig(parent, key, PaperDefault());
}

GenomeSpec GenomeSpec::Library(const std::map<std::string, double>& genes) {
  GenomeSpec spec;
  for (const std::string& name : WalkingGeneNames(genes)) {
    auto it = genes.find(name);
    double value = 0.0;
    if (it != genes.end()) {
      value = it->second;
    } else {
      for (const auto& [n, v] : GaitLibrary::SwitchDefaults()) {
        if (n == name) value = v;
      }
    }
    spec.genes_.push_back(Fixed(name, value, ""));
  }
  const GenomeSpec paper = PaperDefault();
  for (GeneSpec& g : spec.genes_) {
    const std::string base = g.name.substr(g.name.find('.') + 1);
    for (const GeneSpec& p : paper.genes_) {
      if (p.name == base) g.description = p.description;
    }
  }
  return spec;
}

std::vector<std::string> WalkingGeneNames(const std::map<std::string, double>& genes) {
  const GenomeSpec paper = GenomeSpec::PaperDefault();
  std::vector<std::string> base;
  for (const GeneSpec& g : paper.genes()) base.push_back(g.name);
  std::vector<std::string> names = base;
  if (!GaitLibrary::IsLibrary(genes)) return names;
  for (const std::string prefix : {"up.", "down."}) {
    const bool present = std::any_of(genes.begin(), genes.end(), [&](const auto& g) {
      return g.first.compare(0, prefix.size(), prefix) == 0;
    });
    if (!present) continue;
    for (const std::string& b : base) names.push_back(prefix + b);
  }
  for (const auto& [name, value] : GaitLibrary::SwitchDefaults()) names.push_back(name);
  return names;
}

GenomeSpec GenomeSpec::FromConfig(const ConfigReader& parent, const std::string& key,
                                  GenomeSpec base) {
  GenomeSpec spec = std::move(base);
  parent.Allow(key);
  if (!parent.Has(key)) return spec;
  const YAML::Node list = parent.node()[key];
  if (!list.IsSequence()) parent.Fail(key, "expected a list of gene entries");
  std::map<std::string, std::string> seen;  // gene name -> entry path that set it
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = parent.KeyPath(key) + "[" + std::to_string(i) + "]";
    if (!list[i].IsMap()) {
      throw ConfigError(parent.file() + ": " + path +
                        ": expected a mapping like {name: T, lower: 200, upper: 600}");
    }
    ApplyEntry(ConfigReader(list[i], parent.file(), path), spec.genes_, seen);
  }
  return spec;
}

std::vector<std::string> GenomeSpec::FreeNames() const {
  std::vector<std::string> names;
  for (const auto& g : genes_) {
    if (!g.fixed) names.push_back(g.name);
  }
  return names;
}

std::vector<double> GenomeSpec::FreeLower() const {
  std::vector<double> v;
  for (const auto& g : genes_) {
    if (!g.fixed) v.push_back(g.lower);
  }
  return v;
}

std::vector<double> GenomeSpec::FreeUpper() const {
  std::vector<double> v;
  for (const auto& g : genes_) {
    if (!g.fixed) v.push_back(g.upper);
  }
  return v;
}

int GenomeSpec::FreeCount() const {
  int n = 0;
  for (const auto& g : genes_) n += g.fixed ? 0 : 1;
  return n;
}

std::map<std::string, double> GenomeSpec::Expand(const std::vector<double>& free) const {
  if (static_cast<int>(free.size()) != FreeCount()) {
    throw std::invalid_argument("genome has " + std::to_string(free.size()) +
                                " free values, the spec has " + std::to_string(FreeCount()));
  }
  std::map<std::string, double> genes;
  size_t i = 0;
  for (const auto& g : genes_) genes[g.name] = g.fixed ? *g.fixed : free[i++];
  return genes;
}

std::vector<double> GenomeSpec::Compress(const std::map<std::string, double>& genes) const {
  std::vector<double> free;
  for (const auto& g : genes_) {
    if (g.fixed) continue;
    auto it = genes.find(g.name);
    if (it == genes.end()) throw std::invalid_argument("missing free gene '" + g.name + "'");
    free.push_back(it->second);
  }
  return free;
}

}  // namespace walkopt
