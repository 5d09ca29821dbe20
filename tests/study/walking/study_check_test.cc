// The comparison against the paper's published figures.
#include <gtest/gtest.h>

#include <filesystem>

#include "study/run/results_writer.h"
#include "study/walking/check.h"
#include "tests/study/study_test_util.h"

namespace walkopt {
namespace {

namespace fs = std::filesystem;

RunRecord MakeRun(double duration, double dx, double score, bool fell = false,
                  double distance = -1) {
  RunRecord r;
  r.duration_s = duration;
  r.dx = dx;
  r.vx = duration > 0 ? dx / duration : 0;
  r.score = score;
  r.fell = fell;
  r.distance = distance >= 0 ? distance : dx;
  return r;
}

const CheckRow& Row(const std::vector<CheckRow>& rows, const std::string& quantity) {
  for (const auto& r : rows) {
    if (r.published.quantity == quantity) return r;
  }
  throw std::runtime_error("no row " + quantity);
}

TEST(StudyCheckTest, CompareUsesFivePercentAndTheQuantitysDirection) {
  EXPECT_EQ(Compare(8.1, 8.1, true), Verdict::kMatches);
  EXPECT_EQ(Compare(7.7, 8.1, true), Verdict::kMatches);  // -4.9%
  EXPECT_EQ(Compare(7.6, 8.1, true), Verdict::kShort);    // -6.2%
  EXPECT_EQ(Compare(8.6, 8.1, true), Verdict::kBeats);
  EXPECT_EQ(Compare(0.5, 1.0, false), Verdict::kBeats);  // fewer falls is better
  EXPECT_EQ(Compare(1.0, 1.0, false), Verdict::kMatches);
  EXPECT_EQ(ToString(Verdict::kShort), "short");
}

TEST(StudyCheckTest, PublishedTableHoldsThePapersFigures) {
  EXPECT_DOUBLE_EQ(FindPublished("flat", "dx_mean").value, 8.1);
  EXPECT_DOUBLE_EQ(FindPublished("flat", "vx_mean").value, 0.54);
  EXPECT_DOUBLE_EQ(FindPublished("flat", "score_mean").value, 260);
  EXPECT_DOUBLE_EQ(FindPublished("ramp", "dx_mean").value, 4.9);
  EXPECT_DOUBLE_EQ(FindPublished("ramp", "vx_mean").value, 0.326);
  EXPECT_DOUBLE_EQ(FindPublished("long", "past_50m").value, 0.9);
  EXPECT_DOUBLE_EQ(FindPublished("long", "reached_200m").value, 0.1);
  for (const auto& f : PublishedFigures()) EXPECT_FALSE(f.source.empty()) << f.quantity;
  EXPECT_THROW(FindPublished("flat", "nothing"), std::invalid_argument);
}

TEST(StudyCheckTest, ShortNumbersAreMarkedShort) {
  ReplayResult main;
  // A gait that falls after 4 s having walked 1 m: short on everything.
  main.runs = {MakeRun(4, 1, 30, true), MakeRun(4, 1, 30, true), MakeRun(4, 1, 30, true)};
  const auto rows = MainRows("flat", main);
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& r : rows) EXPECT_EQ(r.verdict, Verdict::kShort) << r.published.quantity;
  EXPECT_DOUBLE_EQ(Row(rows, "dx_mean").measured, 1.0);
  EXPECT_DOUBLE_EQ(Row(rows, "vx_mean").measured, 0.25);
}

TEST(StudyCheckTest, PaperLikeNumbersMatchAndBetterOnesBeat) {
  ReplayResult main;
  main.runs = {MakeRun(15, 8.1, 260), MakeRun(15, 8.0, 258), MakeRun(15, 8.2, 262)};
  const auto flat = MainRows("flat", main);
  for (const auto& r : flat) EXPECT_EQ(r.verdict, Verdict::kMatches) << r.published.quantity;
  ReplayResult ramp;
  ramp.runs = {MakeRun(15, 6, 150), MakeRun(15, 6, 150), MakeRun(15, 6, 150)};
  const auto rows = MainRows("ramp", ramp);
  EXPECT_EQ(rows.size(), 3u);  // the ramp score is not published
  EXPECT_EQ(Row(rows, "dx_mean").verdict, Verdict::kBeats);
  EXPECT_EQ(Row(rows, "duration_mean").verdict, Verdict::kMatches);
}

TEST(StudyCheckTest, LongAndTransferRowsCountRuns) {
  ReplayResult long_test;
  for (int i = 0; i < 8; ++i) long_test.runs.push_back(MakeRun(100, 55, 0, true, 55));
  long_test.runs.push_back(MakeRun(100, 30, 0, true, 30));
  RunRecord capped = MakeRun(370, 200, 0, false, 200);
  capped.end_reason = "max_distance";
  long_test.runs.push_back(capped);
  const auto rows = LongRows(long_test);
  EXPECT_EQ(Row(rows, "past_50m").measured_text, "9/10");
  EXPECT_EQ(Row(rows, "past_50m").published_text, "9/10");
  EXPECT_EQ(Row(rows, "past_50m").verdict, Verdict::kMatches);
  EXPECT_EQ(Row(rows, "reached_200m").verdict, Verdict::kMatches);

  ReplayResult fewer;
  fewer.runs.assign(10, MakeRun(60, 20, 0, true, 20));
  EXPECT_EQ(Row(LongRows(fewer), "past_50m").verdict, Verdict::kShort);

  ReplayResult transfer;
  transfer.runs = {MakeRun(3, 0.6, 10, true), MakeRun(3, 0.6, 10, true), MakeRun(3, 0.6, 10, true)};
  EXPECT_EQ(TransferRows(transfer)[0].verdict, Verdict::kMatches);  // falls, as in the paper
  transfer.runs = {MakeRun(15, 4, 100), MakeRun(15, 4, 100), MakeRun(15, 4, 100)};
  EXPECT_EQ(TransferRows(transfer)[0].verdict, Verdict::kBeats);
  EXPECT_EQ(TransferRows(transfer)[0].measured_text, "0/3");
}

TEST(StudyCheckTest, FreshRowsCountFallsAgainstThePapersNone) {
  ReplayResult fresh;
  fresh.runs = {MakeRun(15, 8.1, 260), MakeRun(4, 2, 60, true), MakeRun(15, 8.1, 260)};
  const auto flat = FreshRows("flat", fresh);
  ASSERT_EQ(flat.size(), 3u);
  EXPECT_EQ(Row(flat, "fell").measured_text, "1/3");
  EXPECT_EQ(Row(flat, "fell").verdict, Verdict::kShort);
  fresh.runs[1] = MakeRun(15, 8.1, 260);
  EXPECT_EQ(Row(FreshRows("flat", fresh), "fell").verdict, Verdict::kMatches);
  EXPECT_EQ(Row(FreshRows("flat", fresh), "score_mean").verdict, Verdict::kMatches);
  EXPECT_EQ(FreshRows("ramp", fresh).size(), 2u);  // the ramp score is not published
  // Never the study's own run streams.
  EXPECT_NE(FreshSeed(100), 100u);
  EXPECT_EQ(FreshSeed(100), FreshSeed(100));
}

TEST(StudyRunTableTest, NamesTheRampStopsThatAreScoredAsFalls) {
  std::vector<RunRecord> runs = {MakeRun(15, 3, 120), MakeRun(4, 1, 30, true),
                                 MakeRun(6, 0.5, 28, true)};
  runs[1].end_reason = "fall";
  runs[2].end_reason = "ramp_drift";
  const std::string table = FormatRunTable(runs);
  EXPECT_NE(table.find(" no "), std::string::npos) << table;
  EXPECT_NE(table.find(" yes "), std::string::npos) << table;
  EXPECT_NE(table.find(" drift "), std::string::npos) << table;
  EXPECT_NE(table.find("2/3"), std::string::npos) << table;  // both count as stopped
}

TEST(StudyCheckTest, MarkdownHasOneRowPerFigure) {
  CheckReport report;
  report.individual = "x_best";
  report.terrain = "flat";
  report.main.runs = {MakeRun(4, 1, 30, true)};
  report.rows = MainRows("flat", report.main);
  const std::string md = CheckMarkdown(report);
  EXPECT_NE(md.find("| flat | distance along x per run | 1.000 | 8.100 | m | **short** |"),
            std::string::npos)
      << md;
  const nlohmann::json j = CheckJson(report);
  EXPECT_EQ(j["rows"].size(), 4u);
  EXPECT_EQ(j["rows"][1]["verdict"], "short");
}

TEST(StudyCheckTest, LongRunsCsvHasOneRowPerRun) {
  std::vector<RunRecord> runs = {MakeRun(100, 40, 0, true, 50), MakeRun(370, 200, 0, false, 200)};
  runs[0].dy = 30;
  runs[0].end_reason = "fall";
  runs[0].seed = 7;
  runs[1].end_reason = "max_distance";
  const auto lines = study_test::Lines(LongRunsCsv(runs));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "run,distance_m,duration_s,dx,dy,vx,fell,end_reason,score,seed");
  EXPECT_EQ(lines[1], "1,50,100,40,30,0.4,1,fall,0,7");
  EXPECT_EQ(lines[2], "2,200,370," + FormatDouble(200.0) + ",0," + FormatDouble(200.0 / 370) +
                          ",0,max_distance,0,0");
  EXPECT_EQ(study_test::Lines(LongRunsCsv({})).size(), 1u);  // the header alone
}

TEST(StudyCheckTest, CheckFilesIncludeTheLongRunsOnlyWithALongTest) {
  const study_test::TempDir tmp;
  CheckReport report;
  report.individual = "x_best";
  report.terrain = "flat";
  report.main.runs = {MakeRun(15, 8, 250)};
  report.rows = MainRows("flat", report.main);
  report.has_long = true;
  report.long_test.runs.assign(3, MakeRun(100, 55, 0, true, 55));
  WriteCheckFiles(report, tmp.path().string());
  EXPECT_EQ(study_test::ReadFile(tmp.path() / "check.md"), CheckMarkdown(report));
  EXPECT_EQ(study_test::ReadFile(tmp.path() / "check.json"), CheckJson(report).dump(2) + "\n");
  EXPECT_EQ(study_test::Lines(study_test::ReadFile(tmp.path() / "long_runs.csv")).size(), 4u);

  // A later check without the long test takes the earlier long runs away with it.
  report.has_long = false;
  WriteCheckFiles(report, tmp.path().string());
  EXPECT_TRUE(fs::exists(tmp.path() / "check.json"));
  EXPECT_FALSE(fs::exists(tmp.path() / "long_runs.csv"));
  for (const auto& entry : fs::directory_iterator(tmp.path())) {  // no temporaries left
    EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
  }
}

}  // namespace
}  // namespace walkopt
