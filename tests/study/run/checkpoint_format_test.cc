// checkpoint.json as earlier builds wrote it, before a run record had its one JSON form
// (problems/record_json.h): it still loads for --resume and is written back key for key.
// The files are checkpoints of real studies stopped partway (data/checkpoint_*.json): a flat
// walking study, and a gait library on a course (runs with along, completed and switches).
#include <gtest/gtest.h>

#include <fstream>

#include "study/run/checkpoint.h"
#include "tests/study/study_test_util.h"

namespace walkopt {
namespace {

nlohmann::json ReadJson(const std::string& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

TEST(CheckpointFormatTest, AFlatWalkingCheckpointLoadsAndWritesBackTheSame) {
  const std::string file = study_test::SourcePath("tests/study/run/data/checkpoint_flat.json");
  const std::optional<Checkpoint> c = LoadCheckpoint(file);
  ASSERT_TRUE(c.has_value());
  ASSERT_TRUE(c->best.has_value());
  ASSERT_FALSE(c->best->point.record.runs.empty());
  EXPECT_GT(c->best->point.record.runs[0].duration_s, 0);
  EXPECT_EQ(ToJson(*c), ReadJson(file));
}

TEST(CheckpointFormatTest, ACourseCheckpointKeepsItsCourseAndLibraryFields) {
  const std::string file = study_test::SourcePath("tests/study/run/data/checkpoint_course.json");
  const std::optional<Checkpoint> c = LoadCheckpoint(file);
  ASSERT_TRUE(c.has_value());
  ASSERT_TRUE(c->best.has_value());
  bool along = false, switches = false;
  for (const RunRecord& r : c->best->point.record.runs) {
    along = along || r.along != 0;
    switches = switches || !r.switches.empty();
  }
  EXPECT_TRUE(along);
  EXPECT_TRUE(switches);
  EXPECT_EQ(ToJson(*c), ReadJson(file));
}

}  // namespace
}  // namespace walkopt
