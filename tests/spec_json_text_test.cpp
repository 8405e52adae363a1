#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "campaign/spec/job_json.h"
#include "campaign/spec/json_text.h"
#include "campaign/spec/sweep.h"

namespace ss {
namespace {

std::string Nested(int depth, const std::string& inner = "") {
  return std::string(depth, '[') + inner + std::string(depth, ']');
}

std::string WriteTemporary(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/stickslip_json_text_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(JsonText, NestingUpToTheLimitParses) {
  EXPECT_NO_THROW(ParseJsonText(Nested(kMaxJsonDepth, "1")));
  EXPECT_NO_THROW(ParseJsonText(R"({"a": {"b": [[{"c": 1}]]}})"));
}

TEST(JsonText, OneLevelPastTheLimitIsRefused) {
  try {
    ParseJsonText(Nested(kMaxJsonDepth + 1, "1"));
    FAIL() << "accepted";
  } catch (const JsonTextError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 16 levels"), std::string::npos) << e.what();
  }
}

TEST(JsonText, BrokenTextSaysNotValidJson) {
  try {
    ParseJsonText(R"({"phi": 0.7,)");
    FAIL() << "accepted";
  } catch (const JsonTextError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("not valid JSON", 0), 0u) << e.what();
  }
}

// The bug: 100 000 nested brackets crashed `stickslip campaign` (and `stickslip run`, for a
// job whose phi was that deep) with SIGSEGV in nlohmann's recursive dump().
TEST(JsonText, HundredThousandBracketsInASweepAreRefusedNotACrash) {
  const std::string path = WriteTemporary("deep_sweep.json", Nested(100000));
  try {
    ReadSweepFile(path);
    FAIL() << "accepted";
  } catch (const SweepError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_NE(e.problems()[0].find(path + ": nested deeper"), std::string::npos) << e.what();
  }
  const std::string grid =
      WriteTemporary("deep_grid.json", R"({"name": "x", "seeds": 1, "grids": )" + Nested(100000) + "}");
  EXPECT_THROW(ReadSweepFile(grid), SweepError);
  std::remove(path.c_str());
  std::remove(grid.c_str());
}

TEST(JsonText, HundredThousandBracketsInAJobValueAreRefusedNotACrash) {
  const std::string path = WriteTemporary(
      "deep_job.json", R"({"phi": )" + Nested(100000) + R"(, "mu_d_pb": 0.1, "mu_s_pb": 0.5, "seed": 1, "steps": 10})");
  try {
    ReadJobFile(path);
    FAIL() << "accepted";
  } catch (const JobError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": nested deeper"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(JsonText, AMissingFileSaysCannotOpen) {
  try {
    ReadJobFile("/nonexistent/job.json");
    FAIL() << "accepted";
  } catch (const JobError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/job.json: cannot open");
  }
}

}  // namespace
}  // namespace ss
