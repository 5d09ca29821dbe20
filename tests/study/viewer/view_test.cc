// study view's data path: recording real episodes, the compact JSON and its inverse, the page,
// the jobs of a results folder, and the CLI's bad-input handling.
#include "study/viewer/view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "base/config_reader.h"
#include "study/walking/replay.h"
#include "tests/study/study_test_util.h"

namespace walkopt::study_test {
namespace {

const char kTable4[] = "configs/gaits/paper_table4_flat.yaml";

// Two short runs of the paper's flat gait (2 s each: 81 frames).
std::vector<ViewEpisode> ShortEpisodes(std::vector<std::string> settings = {}) {
  ViewOptions options;
  options.runs = 2;
  options.seed = 7;
  options.settings = std::move(settings);
  options.settings.push_back("episode.time_limit=2");
  return RecordEpisodes(ViewJobs(SourcePath(kTable4), options), options);
}

std::array<double, 3> Rotate(const std::array<double, 7>& pose, const std::array<double, 3>& v) {
  // v' = v + 2w (u x v) + 2 u x (u x v), u the quaternion's vector part.
  const double w = pose[3], ux = pose[4], uy = pose[5], uz = pose[6];
  const double cx = uy * v[2] - uz * v[1], cy = uz * v[0] - ux * v[2], cz = ux * v[1] - uy * v[0];
  const double dx = uy * cz - uz * cy, dy = uz * cx - ux * cz, dz = ux * cy - uy * cx;
  return {pose[0] + v[0] + 2 * (w * cx + dx), pose[1] + v[1] + 2 * (w * cy + dy),
          pose[2] + v[2] + 2 * (w * cz + dz)};
}

TEST(ViewRecordTest, RecordsEveryTickWithoutChangingTheRuns) {
  const std::vector<ViewEpisode> episodes = ShortEpisodes();
  ASSERT_EQ(episodes.size(), 2u);
  ReplayOptions replay;
  replay.runs = 2;
  replay.seed = 7;
  replay.settings = {"episode.time_limit=2"};
  const ReplayResult reference = Replay(LoadIndividual(SourcePath(kTable4)), replay);
  for (size_t r = 0; r < 2; ++r) {
    const ViewEpisode& e = episodes[r];
    EXPECT_EQ(e.label, "paper_table4_flat, run " + std::to_string(r + 1));
    EXPECT_EQ(e.seed, reference.runs[r].seed);
    EXPECT_EQ(e.run.score, reference.runs[r].score);  // recording is only a side effect
    EXPECT_EQ(e.run.end_reason, reference.runs[r].end_reason);
    EXPECT_EQ(e.terrain.type, "flat");
    const size_t ticks = static_cast<size_t>(std::lround(e.run.duration_s / e.control_tick));
    ASSERT_EQ(e.frames.size(), ticks + 1);
    EXPECT_EQ(e.model.bodies.size(), 13u);
    for (const BodyPoses& f : e.frames) {
      ASSERT_EQ(f.poses.size(), e.model.bodies.size());
      ASSERT_EQ(f.contacts.size(), e.model.spheres.size());
    }
    // Standing after the settle: every sole sphere touches, nothing else does.
    for (size_t s = 0; s < e.model.spheres.size(); ++s) {
      EXPECT_EQ(e.frames[0].contacts[s] != 0, e.model.spheres[s].foot >= 0) << "sphere " << s;
    }
    EXPECT_NEAR(e.frames.back().poses[0][0] - e.frames[0].poses[0][0], e.run.dx, 1e-12);
  }
}

TEST(ViewRecordTest, GeometryJoinsEveryBodyToItsParent) {
  const ViewEpisode e = ShortEpisodes().front();
  const ModelGeometry& m = e.model;
  EXPECT_GE(m.boxes.size(), 20u);
  for (const auto& b : m.boxes) {
    for (double s : b.size) EXPECT_TRUE(s >= 0.01 && s <= 0.3) << b.link;
  }
  // Each body's origin (its joint) is the end of a segment drawn in another body.
  const std::vector<std::array<double, 7>>& poses = e.frames[0].poses;
  for (size_t b = 1; b < m.bodies.size(); ++b) {
    double best = 1e9;
    for (const auto& s : m.segments) {
      if (s.body == static_cast<int>(b)) continue;
      const auto end = Rotate(poses[static_cast<size_t>(s.body)], s.to);
      best = std::min(best,
                      std::hypot(end[0] - poses[b][0], end[1] - poses[b][1], end[2] - poses[b][2]));
    }
    EXPECT_LT(best, 1e-9) << m.bodies[b];
  }
}

TEST(ViewJsonTest, RoundTripsToTheEncodingsPrecision) {
  const std::vector<ViewEpisode> episodes = ShortEpisodes({"terrain.type=ramp"});
  const nlohmann::json data = ViewJson(episodes);
  EXPECT_EQ(data["models"].size(), 1u);  // both runs walk the same robot
  const std::vector<ViewEpisode> back = ParseViewJson(nlohmann::json::parse(data.dump()), "mem");
  ASSERT_EQ(back.size(), episodes.size());
  for (size_t i = 0; i < back.size(); ++i) {
    const ViewEpisode &a = episodes[i], &b = back[i];
    EXPECT_EQ(b.label, a.label);
    EXPECT_EQ(b.seed, a.seed);
    EXPECT_EQ(b.terrain.type, "ramp");
    EXPECT_EQ(b.terrain.ramp_angle_deg, 5.0);
    EXPECT_EQ(b.terrain.ramp_start_x, 0.5);
    EXPECT_EQ(b.run.score, a.run.score);
    EXPECT_EQ(b.run.end_reason, a.run.end_reason);
    ASSERT_EQ(b.frames.size(), a.frames.size());
    double worst = 0;
    for (size_t f = 0; f < a.frames.size(); ++f) {
      EXPECT_EQ(b.frames[f].contacts, a.frames[f].contacts) << "frame " << f;
      EXPECT_NEAR(b.frames[f].t, a.frames[f].t, 1e-12);
      for (size_t k = 0; k < a.frames[f].poses.size(); ++k) {
        for (size_t c = 0; c < 7; ++c) {
          worst = std::max(worst, std::abs(b.frames[f].poses[k][c] - a.frames[f].poses[k][c]));
        }
      }
    }
    EXPECT_LE(worst, 0.5e-4 + 1e-12);  // half a unit of 1e-4: rounding, no drift
  }
}

TEST(ViewJsonTest, CorruptRecordingsNameTheKey) {
  nlohmann::json data = ViewJson({ShortEpisodes().front()});
  nlohmann::json cut = data;
  cut["episodes"][0]["poses"].erase(cut["episodes"][0]["poses"].begin());
  try {
    ParseViewJson(cut, "rec.json");
    FAIL() << "a short pose list was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("rec.json: episodes[0].poses: expected"),
              std::string::npos)
        << e.what();
  }
  nlohmann::json bad_body = data;
  bad_body["models"][0]["boxes"][3]["body"] = 99;
  EXPECT_THROW(ParseViewJson(bad_body, "rec.json"), ConfigError);
  nlohmann::json bad_flip = data;
  bad_flip["episodes"][0]["contacts"][0] = {5, 3};
  EXPECT_THROW(ParseViewJson(bad_flip, "rec.json"), ConfigError);
  EXPECT_THROW(ParseViewJson(nlohmann::json::object(), "rec.json"), ConfigError);
}

TEST(ViewPageTest, InlinesEverythingAndKeepsTheDataParseable) {
  std::vector<ViewEpisode> episodes = {ShortEpisodes().front()};
  episodes[0].label = "a </script> label";
  const nlohmann::json data = ViewJson(episodes);
  const std::string page = ViewPage(data, "t <1>");
  EXPECT_EQ(page.find("@DATA@"), std::string::npos);
  EXPECT_EQ(page.find("/*@THREE@*/"), std::string::npos);
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos);  // three.js itself
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("<title>t &lt;1&gt;</title>"), std::string::npos);
  const std::string open = "<script id=\"walkopt-data\" type=\"application/json\">";
  const size_t begin = page.find(open) + open.size();
  const size_t end = page.find("</script>", begin);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(page.substr(begin, end - begin)), data);
}

TEST(ViewJobsTest, AResultsFolderShowsEachGenerationsBest) {
  TempDir tmp;
  WriteFile(tmp.path() / "best.yaml", ReadFile(SourcePath(kTable4)));
  WriteFile(tmp.path() / "evaluations.csv",
            "index,generation,seed,T,A,fitness\n"
            "0,1,11,290,-0.8,50\n"
            "1,1,12,291,-0.7,60\n"
            "2,2,18446744073709551557,292,-0.6,55\n");
  const std::vector<ViewJob> jobs = ViewJobs(tmp.path().string(), ViewOptions());
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].label, "generation 1");
  EXPECT_EQ(jobs[0].seed, 12u);
  EXPECT_EQ(jobs[0].individual.genes.at("T"), 291);
  EXPECT_EQ(jobs[0].runs, 1);
  EXPECT_EQ(jobs[1].seed, 18446744073709551557ULL);  // the full 64 bits
  EXPECT_EQ(jobs[1].individual.genes.at("A"), -0.6);
  ViewOptions best;
  best.best_only = true;
  best.runs = 2;
  const std::vector<ViewJob> one = ViewJobs(tmp.path().string(), best);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].runs, 2);
}

TEST(ViewCliTest, BadInputIsOneLineExit2AndNoPage) {
  TempDir tmp;
  const std::string page = tmp / "v.html";
  WriteFile(tmp.path() / "bad.json", "{\"format\": \"walkopt-view\", \"version\": 1, ");
  WriteFile(tmp.path() / "short.json",
            "{\"format\":\"walkopt-view\",\"version\":1,\"pose_scale\":10000,\"models\":[],"
            "\"episodes\":[]}");
  for (const std::string& input : {tmp / "missing.yaml", tmp / "bad.json", tmp / "short.json"}) {
    const CliResult r = RunStudyCli("view " + Quote(input) + " --out " + Quote(page));
    EXPECT_EQ(r.code, 2) << input << ": " << r.err;
    EXPECT_EQ(NewlineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(input), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(page));
  }
  const CliResult both = RunStudyCli("view " + Quote(SourcePath(kTable4)) + " --compare a b");
  EXPECT_EQ(both.code, 2);
}

TEST(ViewCliTest, ARecordingWrittenByDataMakesTheSamePage) {
  TempDir tmp;
  const std::string first = tmp / "a.html", data = tmp / "a.json", second = tmp / "b.html";
  const CliResult r = RunStudyCli("view " + Quote(SourcePath(kTable4)) +
                                  " --runs 1 --set episode.time_limit=1 --title T --out " +
                                  Quote(first) + " --data " + Quote(data));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("1 episode(s), 41 frames"), std::string::npos) << r.out;
  const CliResult again = RunStudyCli("view " + Quote(data) + " --title T --out " + Quote(second));
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_EQ(ReadFile(first), ReadFile(second));
}

TEST(ViewCliTest, CompareShowsOneRunOfEachOnItsOwnTerrain) {
  TempDir tmp;
  const std::string page = tmp / "c.html", data = tmp / "c.json";
  const CliResult r =
      RunStudyCli("view --compare " + Quote(SourcePath(kTable4)) + " " +
                  Quote(SourcePath("configs/gaits/paper_table6_ramp.yaml")) +
                  " --set episode.time_limit=1 --out " + Quote(page) + " --data " + Quote(data));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<ViewEpisode> episodes = LoadViewJson(data);
  ASSERT_EQ(episodes.size(), 2u);
  EXPECT_EQ(episodes[0].label, "paper_table4_flat");
  EXPECT_EQ(episodes[0].terrain.type, "flat");
  EXPECT_EQ(episodes[1].label, "paper_table6_ramp");
  EXPECT_EQ(episodes[1].terrain.type, "ramp");
  EXPECT_TRUE(fs::exists(page));
}

}  // namespace
}  // namespace walkopt::study_test
