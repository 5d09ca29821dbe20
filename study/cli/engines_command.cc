// study engines: the same gaits replayed on each physics engine (env.engine), side by side.
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "base/config_reader.h"
#include "study/cli/commands.h"
#include "study/walking/replay.h"

namespace walkopt {
namespace {

struct EnginesFlags {
  std::vector<std::string> gaits;
  std::string engines = "simbody,mujoco";
  std::optional<int> runs;
  uint64_t seed = 0;
  int threads = 1;
  std::vector<std::string> settings;
  bool json = false;
};

struct EngineCell {
  std::string engine;
  int runs = 0, falls = 0;
  double vx = 0, distance = 0, score = 0;
  double real_time_factor = 0;  // simulated episode seconds per wall second
};

struct GaitRow {
  std::string gait, robot, terrain;
  bool coupled_override = false;  // pinned to servo_solve diagonal, walked coupled
  std::vector<EngineCell> cells;
};

std::vector<std::string> SplitEngines(const std::string& list) {
  std::vector<std::string> engines;
  std::stringstream in(list);
  for (std::string e; std::getline(in, e, ',');) {
    if (e != "simbody" && e != "mujoco") {
      throw ConfigError("--engines: unknown engine '" + e + "' (simbody, mujoco)");
    }
    engines.push_back(e);
  }
  if (engines.empty()) throw ConfigError("--engines: no engine given");
  return engines;
}

EngineCell RunOn(const Individual& individual, const EnginesFlags& f, const std::string& engine,
                 GaitRow& row) {
  ReplayOptions options;
  options.runs = f.runs;
  options.seed = f.seed;
  options.threads = f.threads;
  options.settings = f.settings;
  if (row.coupled_override) options.settings.push_back("env.servo_solve=coupled");
  options.settings.push_back("env.engine=" + engine);
  const auto start = std::chrono::steady_clock::now();
  const ReplayResult r = Replay(individual, options);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  row.robot = r.robot;
  row.terrain = r.terrain;
  EngineCell c;
  c.engine = engine;
  double simulated = 0;
  for (const RunRecord& run : r.runs) {
    c.runs += 1;
    c.falls += run.fell ? 1 : 0;
    c.vx += run.vx / r.runs.size();
    c.distance += run.distance / r.runs.size();
    c.score += run.score / r.runs.size();
    simulated += run.duration_s;
  }
  c.real_time_factor = wall > 0 ? simulated / wall : 0;
  return c;
}

std::string Fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

// Markdown: one row per gait, per engine falls / Vx / distance / real-time factor, then each
// other engine's Vx as a fraction of the first's.
std::string FormatEngineTable(const std::vector<GaitRow>& rows) {
  if (rows.empty()) return "";
  const std::vector<EngineCell>& first = rows[0].cells;
  std::ostringstream out;
  out << "| gait | robot | terrain |";
  for (const EngineCell& c : first) {
    out << " " << c.engine << " falls | " << c.engine << " Vx (m/s) | " << c.engine
        << " dist (m) | " << c.engine << " RTF |";
  }
  for (size_t e = 1; e < first.size(); ++e)
    out << " Vx " << first[e].engine << "/" << first[0].engine << " |";
  out << "\n|---|---|---|";
  for (size_t e = 0; e < first.size(); ++e) out << "---|---|---|---|";
  for (size_t e = 1; e < first.size(); ++e) out << "---|";
  out << "\n";
  for (const GaitRow& row : rows) {
    out << "| " << row.gait << (row.coupled_override ? " *" : "") << " | " << row.robot << " | "
        << row.terrain << " |";
    for (const EngineCell& c : row.cells) {
      out << " " << c.falls << "/" << c.runs << " | " << Fixed(c.vx, 3) << " | "
          << Fixed(c.distance, 2) << " | " << Fixed(c.real_time_factor, 1) << " |";
    }
    for (size_t e = 1; e < row.cells.size(); ++e) {
      const double base = row.cells[0].vx;
      out << " " << (base != 0 ? Fixed(row.cells[e].vx / base, 2) : std::string("-")) << " |";
    }
    out << "\n";
  }
  bool any = false;
  for (const GaitRow& row : rows) any |= row.coupled_override;
  if (any) {
    out << "\n* pinned to servo_solve diagonal, which only Simbody has: walked with "
           "servo_solve coupled on every engine.\n";
  }
  return out.str();
}

nlohmann::json EngineJson(const std::vector<GaitRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const GaitRow& row : rows) {
    nlohmann::json j = {{"gait", row.gait},
                        {"robot", row.robot},
                        {"terrain", row.terrain},
                        {"servo_solve_overridden", row.coupled_override}};
    for (const EngineCell& c : row.cells) {
      j["engines"][c.engine] = {{"runs", c.runs},        {"falls", c.falls},
                                {"vx_mean", c.vx},       {"distance_mean", c.distance},
                                {"score_mean", c.score}, {"real_time_factor", c.real_time_factor}};
    }
    out.push_back(j);
  }
  return out;
}

}  // namespace

void RegisterEnginesCommand(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<EnginesFlags>();
  CLI::App* cmd = app.add_subcommand(
      "engines", "Replay gaits on each physics engine and put them side by side (markdown)");
  cmd->add_option("gaits", f->gaits, "Individual YAML files or results folders")->required();
  cmd->add_option("--engines", f->engines, "Comma-separated engines, the first the reference");
  cmd->add_option("--runs", f->runs, "Episodes per gait and engine (default: the individual's)");
  cmd->add_option("--seed", f->seed, "Seed; run r uses RunSeed(seed, r)");
  cmd->add_option("--threads", f->threads,
                  "Runs in parallel (default 1, so the real-time factors compare)");
  cmd->add_option("--set", f->settings, "KEY=VALUE inside each individual's problem (repeatable)")
      ->allow_extra_args(false);
  cmd->add_flag("--json", f->json, "Print JSON instead of the table");
  cmd->callback([f, &exit_code] {
    const std::vector<std::string> engines = SplitEngines(f->engines);
    std::vector<Individual> individuals;  // all loaded first: a bad file fails before any run
    for (const std::string& gait : f->gaits) individuals.push_back(LoadReplayIndividual(gait));
    std::vector<GaitRow> rows;
    for (size_t g = 0; g < individuals.size(); ++g) {
      GaitRow row;
      row.gait = individuals[g].name;
      // MuJoCo takes the coupled servo solve only; a gait pinned to the diagonal one is walked
      // coupled on every engine, so the columns compare one motor model.
      ReplayOptions probe;
      probe.settings = f->settings;
      row.coupled_override =
          ReplayProblem(individuals[g], probe)->env_config().servo_solve == ServoSolve::kDiagonal;
      for (const std::string& engine : engines) {
        row.cells.push_back(RunOn(individuals[g], *f, engine, row));
      }
      rows.push_back(row);
      if (!f->json) std::cerr << "engines: " << row.gait << " done\n";
    }
    std::cout << (f->json ? EngineJson(rows).dump(2) + "\n" : FormatEngineTable(rows));
    exit_code = 0;
  });
}

}  // namespace walkopt
