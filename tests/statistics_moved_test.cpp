// The statistics moved from Python to C++ (issue 37, "Statistics once") against the values the
// old Python functions gave on the same runs, frozen in data/moved_statistics_python.json by
// data/freeze_old_python_statistics.py (which says which function each value comes from). The
// runs are data/moved_statistics.h5: a small campaign's archive, two points of two seeds,
// analysed under settings that give every run sticks, gaps between them and samples beyond the
// PDFs' ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/seed_aggregate.h"
#include "campaign/exec/reanalysis.h"
#include "campaign/format/run_file.h"
#include "campaign/format/stored_analysis.h"
#include "campaign/h5/h5file.h"

namespace ss {
namespace {

const std::string kArchive = std::string(STICKSLIP_SOURCE_DIR) + "/tests/data/moved_statistics.h5";
// Both languages' least squares and means round differently; the values agree far closer than
// any physics asks.
constexpr double kRelative = 1e-9;

nlohmann::json Frozen() {
  std::ifstream in(std::string(STICKSLIP_SOURCE_DIR) + "/tests/data/moved_statistics_python.json");
  return nlohmann::json::parse(in);
}

// A frozen value: null was NaN.
void ExpectClose(double cpp, const nlohmann::json& python, const std::string& what) {
  if (python.is_null()) {
    EXPECT_TRUE(std::isnan(cpp)) << what << ": C++ " << cpp << ", Python NaN";
    return;
  }
  const double p = python.get<double>();
  EXPECT_NEAR(cpp, p, kRelative * std::max(1.0, std::fabs(p))) << what;
}

struct Analysed {
  std::map<std::string, RunStatistics> runs;               // by job id
  std::map<std::string, std::vector<std::string>> points;  // point id -> job ids
};

Analysed AnalyseFixture() {
  const AnalysisDef def = ReanalysisSettings(kArchive, AnalysisChanges{});
  h5::File file = h5::File::OpenReadOnly(kArchive);
  h5::Group runs = file.Root().OpenGroup("runs");
  Analysed a;
  for (const std::string& id : runs.Children()) {
    const h5::Group run = runs.OpenGroup(id);
    a.runs[id] = AnalyzeSeries(run, def);
    a.points[run.GetAttrString("point_id")].push_back(id);
  }
  return a;
}

TEST(MovedStatistics, TheFixtureHasWhatTheComparisonNeeds) {
  const nlohmann::json frozen = Frozen();
  const Analysed a = AnalyseFixture();
  ASSERT_EQ(a.runs.size(), 4u);
  ASSERT_EQ(a.points.size(), 2u);
  int rises = 0, gaps = 0, releases = 0;
  for (const auto& [id, st] : a.runs) {
    rises += static_cast<int>(st.stick_rises.size());
    gaps += static_cast<int>(st.slip_ringdowns.size());
    for (const StickRelease& r : st.releases) releases += std::isfinite(r.time);
    EXPECT_GT(st.force_pdf.outside_fraction, 0.0) << id;  // so the pooling rule matters
  }
  EXPECT_GE(rises, 8);
  EXPECT_GE(gaps, 4);
  EXPECT_GE(releases, 10);
}

TEST(MovedStatistics, StickRiseEqualsTheOldPythonPerRun) {
  const nlohmann::json frozen = Frozen();
  for (const auto& [id, st] : AnalyseFixture().runs) {
    const nlohmann::json& p = frozen["runs"][id];
    ASSERT_EQ(st.stick_rises.size(), p["stick_rise_ratio"].size()) << id;
    for (std::size_t i = 0; i < st.stick_rises.size(); ++i) {
      ExpectClose(st.stick_rises[i].ratio, p["stick_rise_ratio"][i], id + " ratio");
      ExpectClose(st.stick_rises[i].r2, p["stick_rise_r2"][i], id + " r2");
    }
  }
}

TEST(MovedStatistics, SlipRingdownEqualsTheOldPythonPerRun) {
  const nlohmann::json frozen = Frozen();
  for (const auto& [id, st] : AnalyseFixture().runs) {
    const nlohmann::json& p = frozen["runs"][id];
    ASSERT_EQ(st.slip_ringdowns.size(), p["ringdown"].size()) << id;
    for (std::size_t i = 0; i < st.slip_ringdowns.size(); ++i) {
      const SlipRingdown& r = st.slip_ringdowns[i];
      ExpectClose(r.ringdown, p["ringdown"][i][0], id + " ringdown");
      ExpectClose(r.gap, p["ringdown"][i][1], id + " gap");
      ExpectClose(r.peak_energy, p["ringdown"][i][2], id + " peak energy");
      ExpectClose(r.near_drive, p["ringdown"][i][3], id + " near drive");
    }
    const RingdownSummary s = SummarizeRingdowns(st.slip_ringdowns);
    const nlohmann::json& q = p["ringdown_summary"];
    ASSERT_FALSE(q.is_null()) << id;
    ExpectClose(s.ringdown_q1, q["ringdown"][0], id + " ringdown q1");
    ExpectClose(s.ringdown_median, q["ringdown"][1], id + " ringdown median");
    ExpectClose(s.ringdown_q3, q["ringdown"][2], id + " ringdown q3");
    ExpectClose(s.gap_q1, q["gap"][0], id + " gap q1");
    ExpectClose(s.gap_median, q["gap"][1], id + " gap median");
    ExpectClose(s.gap_q3, q["gap"][2], id + " gap q3");
    ExpectClose(s.peak_energy_median, q["peak_energy_median"], id + " peak median");
    ExpectClose(s.near_drive, q["near_drive"], id + " near drive share");
  }
}

TEST(MovedStatistics, StickReleaseEqualsJamSwapsPerSavePoint) {
  const nlohmann::json frozen = Frozen();
  for (const auto& [id, st] : AnalyseFixture().runs) {
    const nlohmann::json& p = frozen["runs"][id]["releases"];
    ASSERT_EQ(st.releases.size(), p.size()) << id;
    for (std::size_t i = 0; i < st.releases.size(); ++i) {
      ExpectClose(st.releases[i].start, p[i][0], id + " start");
      ExpectClose(st.releases[i].time, p[i][1], id + " release time");
      ExpectClose(st.releases[i].force, p[i][2], id + " release force");
    }
  }
}

TEST(MovedStatistics, PointStatisticsEqualTheOldPython) {
  const nlohmann::json frozen = Frozen();
  const Analysed a = AnalyseFixture();
  for (const auto& [point, ids] : a.points) {
    const nlohmann::json& p = frozen["points"][point];
    std::vector<RunStatistics> runs;
    for (const std::string& id : ids) runs.push_back(a.runs.at(id));
    const PointAggregate agg = AggregateSeeds(runs);
    ExpectClose(agg.force_p10.se, p["force_p10_se"], point + " force_p10_se");
    ExpectClose(agg.force_p90.se, p["force_p90_se"], point + " force_p90_se");
    ExpectClose(agg.stick_rise.mean, p["stick_rise"]["stick_rise"], point + " stick_rise");
    ExpectClose(agg.stick_rise.se, p["stick_rise"]["stick_rise_se"], point + " stick_rise_se");
    ExpectClose(agg.stick_rise_r2_median, p["stick_rise"]["stick_rise_r2_median"], point + " r2 median");
    // Python's pool carries the share beyond the range as one more bin, as wide as the last.
    for (const auto& [name, pdf] :
         {std::pair{"velocity_pdf", agg.velocity_pdf_pooled}, std::pair{"force_pdf", agg.force_pdf_pooled}}) {
      const nlohmann::json& q = p[name];
      const std::size_t bins = pdf.density.size();
      ASSERT_EQ(q["density"].size(), bins + 1) << point << " " << name;
      for (std::size_t i = 0; i <= bins; ++i) ExpectClose(pdf.edges[std::min(i, bins)], q["edges"][i], "edge");
      for (std::size_t i = 0; i < bins; ++i) ExpectClose(pdf.density[i], q["density"][i], point + " " + name);
      const double width = pdf.edges[bins] - pdf.edges[bins - 1];
      ExpectClose(pdf.outside_fraction, q["density"][bins].get<double>() * width, point + " " + name + " outside");
    }
  }
}

}  // namespace
}  // namespace ss

namespace ss {
namespace {

// A copy of the fixture to write into.
std::string WritableCopy(const std::string& name) {
  const std::string path = std::string(::testing::TempDir()) + "/" + name;
  std::ifstream in(kArchive, std::ios::binary);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << in.rdbuf();
  return path;
}

TEST(StoredEvents, ARunsAnalysisStoresItsEventsAndReadsThemBack) {
  const std::string path = WritableCopy("events_round_trip.h5");
  const AnalysisDef def = ReanalysisSettings(path, AnalysisChanges{});
  h5::File file = h5::File::OpenReadWrite(path);
  h5::Group run = file.Root().OpenGroup("runs/d1f2b0f72a3b566a");
  const RunStatistics written = AnalyzeStoredRun(run, def);
  ASSERT_FALSE(written.stick_rises.empty());
  const RunStatistics read = ReadAnalysis(run);
  EXPECT_TRUE(read.stick_rises_stored);
  ASSERT_EQ(read.stick_rises.size(), written.stick_rises.size());
  EXPECT_EQ(read.stick_rises[0].ratio, written.stick_rises[0].ratio);
  ASSERT_EQ(read.slip_ringdowns.size(), written.slip_ringdowns.size());
  EXPECT_EQ(read.slip_ringdowns.back().ringdown, written.slip_ringdowns.back().ringdown);
  ASSERT_EQ(read.releases.size(), written.releases.size());
  EXPECT_EQ(read.releases[1].time, written.releases[1].time);
  const h5::Group a = run.OpenGroup("analysis");
  EXPECT_EQ(a.GetAttrDouble("ringdown_median"), SummarizeRingdowns(written.slip_ringdowns).ringdown_median);
  EXPECT_EQ(ReadAnalysis(run).stick_rises.size(), written.stick_rises.size());
}

TEST(StoredEvents, AnAnalysisStoredBeforeTheRisesSaysSoAndASlimCopysKeptRisesAreRead) {
  const std::string path = WritableCopy("events_older.h5");
  h5::File file = h5::File::OpenReadWrite(path);
  h5::Group run = file.Root().OpenGroup("runs/d1f2b0f72a3b566a");
  h5::Group a = run.OpenGroup("analysis");
  for (const char* name : {"stick_rise_ratio", "stick_rise_r2", "ringdown_time", "ringdown_gap", "ringdown_peak_energy",
                           "ringdown_near_drive", "release_start", "release_time", "release_force"})
    a.Remove(name);
  RunStatistics older = ReadAnalysis(run);
  EXPECT_FALSE(older.stick_rises_stored);
  EXPECT_TRUE(older.slip_ringdowns.empty());
  EXPECT_EQ(AggregateSeeds({older}).runs_without_stick_rises, 1);
  EXPECT_TRUE(std::isnan(AggregateSeeds({older}).stick_rise.mean));
  // The Python slim tool kept them as rows (ratio, R^2) in the run group.
  run.WriteDataset("stick_rise", std::vector<double>{0.9, 0.99, 0.7, 0.95}, "1", {2, 2});
  const RunStatistics slim = ReadAnalysis(run);
  EXPECT_TRUE(slim.stick_rises_stored);
  ASSERT_EQ(slim.stick_rises.size(), 2u);
  EXPECT_EQ(slim.stick_rises[1].ratio, 0.7);
  EXPECT_EQ(slim.stick_rises[1].r2, 0.95);
}

}  // namespace
}  // namespace ss
