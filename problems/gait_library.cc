#include "problems/gait_library.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace walkopt {
namespace {

constexpr const char* kPrefixes[3] = {"", "up.", "down."};

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

// The genes under `prefix`, without it.
std::map<std::string, double> GaitGenes(const std::map<std::string, double>& genes,
                                        const std::string& prefix) {
  std::map<std::string, double> out;
  for (const auto& [name, value] : genes) {
    if (prefix.empty() ? name.find('.') == std::string::npos : StartsWith(name, prefix)) {
      out[name.substr(prefix.size())] = value;
    }
  }
  return out;
}

double GeneOr(const std::map<std::string, double>& genes, const std::string& name) {
  auto it = genes.find(name);
  if (it != genes.end()) return it->second;
  for (const auto& [n, v] : GaitLibrary::SwitchDefaults()) {
    if (n == name) return v;
  }
  throw std::invalid_argument("gait library: no gene '" + name + "'");
}

// Smooth 0 -> 1 with zero slope at both ends, so the blend adds no jerk at its edges.
double SmoothStep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

}  // namespace

const std::vector<std::pair<std::string, double>>& GaitLibrary::SwitchDefaults() {
  // 2.5 and 1.5 degrees: between flat ground and a 5 degree slope, with hysteresis.
  static const std::vector<std::pair<std::string, double>> defaults = {
      {"Su", 0.044}, {"Sd", 0.044}, {"Sf", 0.026}, {"Sb", 0.25}, {"Sc", 2},
      {"Zf", 0.0},   {"Zu", 0.0},   {"Zd", 0.0},   {"St", 0.0},  {"Sl", 0.0},
      {"Ss", 1.0},   {"Sw", 0.0},   {"Sk", 0.0},   {"Sg", 0.0},  {"Sj", 0.25}};
  return defaults;
}

const char* GaitLibrary::TerrainName(int terrain) {
  static const char* names[3] = {"flat", "up", "down"};
  return names[std::clamp(terrain, 0, 2)];
}

bool GaitLibrary::IsLibrary(const std::map<std::string, double>& genes) {
  return std::any_of(genes.begin(), genes.end(), [](const auto& g) {
    return StartsWith(g.first, "up.") || StartsWith(g.first, "down.");
  });
}

GaitLibrary::GaitLibrary(const std::map<std::string, double>& genes, double control_tick_s)
    : up_threshold_(GeneOr(genes, "Su")),
      down_threshold_(GeneOr(genes, "Sd")),
      flat_threshold_(GeneOr(genes, "Sf")),
      blend_s_(GeneOr(genes, "Sb")),
      confirm_cycles_(static_cast<int>(std::lround(GeneOr(genes, "Sc")))),
      flat_reading_{GeneOr(genes, "Zf"), GeneOr(genes, "Zu"), GeneOr(genes, "Zd")},
      tick_s_(control_tick_s),
      trend_(GeneOr(genes, "St")),
      leave_cycles_(static_cast<int>(std::lround(GeneOr(genes, "Sl")))),
      settle_cycles_(static_cast<int>(std::lround(GeneOr(genes, "Ss")))),
      crest_window_(static_cast<int>(std::lround(GeneOr(genes, "Sw")))),
      crest_level_(GeneOr(genes, "Sk")),
      crest_blend_s_(GeneOr(genes, "Sj")),
      crest_target_(GeneOr(genes, "Sg") >= 0.5 ? kDown : kFlat) {
  if (crest_window_ > 0) crest_readings_.assign(crest_window_, 0.0);
  for (int t = 0; t < 3; ++t) {
    const std::map<std::string, double> own = GaitGenes(genes, kPrefixes[t]);
    if (t == kFlat || !own.empty()) gaits_[t] = std::make_unique<SinusoidGait>(own, tick_s_);
  }
  for (double v : {up_threshold_, down_threshold_, flat_threshold_, blend_s_, GeneOr(genes, "Sc"),
                   trend_, GeneOr(genes, "Sl"), GeneOr(genes, "Ss"), GeneOr(genes, "Sw"),
                   crest_level_, GeneOr(genes, "Sg"), crest_blend_s_}) {
    if (!std::isfinite(v) || v < 0) {
      throw std::invalid_argument(
          "gait library: genes Su, Sd, Sf, Sb, Sc, St, Sl, Ss, Sw, Sk, Sg, Sj must be finite and "
          ">= 0");
    }
  }
  for (double z : flat_reading_) {
    if (!std::isfinite(z))
      throw std::invalid_argument("gait library: genes Zf, Zu, Zd must be finite");
  }
}

void GaitLibrary::EndCycle() {
  const double last = slope_estimate_;
  if (slope_count_ > 0) {
    slope_estimate_ = slope_sum_ / slope_count_ - flat_reading_[active_];
  }
  // The slope a cycle ahead, extrapolated from the last two cycles (St = 0: this cycle's).
  const double ahead = slope_estimate_ + trend_ * (slope_estimate_ - last);
  slope_sum_ = 0;
  slope_count_ = 0;
  ++cycles_;
  // The first gait ramps its amplitude in over 4 cycles, and the cycle of a blend is neither
  // gait's: neither is read.
  if (cycles_ <= 4 || previous_ >= 0 || settle_ > 0) {
    settle_ = std::max(0, settle_ - 1);
    pending_count_ = 0;
    return;
  }
  const int want = Decide(ahead);
  if (want == active_) {
    pending_count_ = 0;
    return;
  }
  pending_count_ = want == pending_ ? pending_count_ + 1 : 1;
  pending_ = want;
  const int confirm = active_ != kFlat && leave_cycles_ > 0 ? leave_cycles_ : confirm_cycles_;
  if (pending_count_ < std::max(1, confirm)) return;
  SwitchTo(want, blend_s_, slope_estimate_);
}

void GaitLibrary::SwitchTo(int terrain, double blend_s, double slope) {
  switches_.push_back({tick_ * tick_s_, active_, terrain, slope});
  previous_ = active_;
  active_ = terrain;
  blend_left_ = blend_s;
  blend_total_s_ = blend_s;
  pending_count_ = 0;
  settle_ = settle_cycles_;
  crest_next_ = 0;
  crest_full_ = false;
  gaits_[active_]->StartSteady();
}

void GaitLibrary::ReadCrest(const GaitSenses& s) {
  if (active_ != kUp || !s.stance) return;
  crest_readings_[crest_next_] = -s.stance_foot_pitch - flat_reading_[kUp];
  crest_next_ = (crest_next_ + 1) % crest_window_;
  crest_full_ = crest_full_ || crest_next_ == 0;
  // Not during a blend or the cycles after it: the robot is between two gaits.
  if (!crest_full_ || previous_ >= 0 || settle_ > 0) return;
  double sum = 0;
  for (double r : crest_readings_) sum += r;
  const double slope = sum / crest_window_;
  if (slope >= -crest_level_) return;
  const int to = gaits_[crest_target_] ? crest_target_ : kFlat;
  // Cycle sums so far are the up gait's; the new gait reads from its own cycle start.
  slope_sum_ = 0;
  slope_count_ = 0;
  SwitchTo(to, crest_blend_s_, slope);
}

int GaitLibrary::Decide(double slope) const {
  int want = active_;
  if (slope > up_threshold_) {
    want = kUp;
  } else if (slope < -down_threshold_) {
    want = kDown;
  } else if (std::abs(slope) < flat_threshold_) {
    want = kFlat;
  }
  return gaits_[want] ? want : kFlat;
}

std::vector<double> GaitLibrary::NextTargets(const GaitSenses& s) {
  if (s.stance) {
    slope_sum_ += -s.stance_foot_pitch;
    ++slope_count_;
  }
  auto run = [&s](SinusoidGait& gait) {
    return gait.NextTargets(s.torso_yaw, s.lateral_offset, s.torso_pitch, s.torso_roll);
  };
  std::vector<double> targets = run(*gaits_[active_]);
  if (previous_ >= 0) {
    const std::vector<double> old = run(*gaits_[previous_]);
    blend_left_ -= tick_s_;
    const double w = blend_total_s_ > 0 ? SmoothStep(1.0 - blend_left_ / blend_total_s_) : 1.0;
    for (size_t i = 0; i < targets.size(); ++i) targets[i] = old[i] + w * (targets[i] - old[i]);
    if (blend_left_ <= 1e-9) previous_ = -1;
  }
  ++tick_;
  const int before = active_;
  if (gaits_[active_]->cycle_ended()) EndCycle();
  if (crest_window_ > 0 && active_ == before && cycles_ > 4) ReadCrest(s);
  return targets;
}

}  // namespace walkopt
