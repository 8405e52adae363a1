// The campaign archive as readers see it (README, "Archive layout"): the planned jobs, the
// constants, each run's point id, and the seed-aggregated table with its pooled PDFs, built from
// a run store of real (short) runs. And that storing runs does not rewrite the table.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "analysis/seed_aggregate.h"
#include "campaign/format/run_file.h"
#include "campaign/format/slim_copy.h"
#include "campaign/format/stored_analysis.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/parameter_point.h"
#include "campaign/spec/sweep.h"
#include "campaign/store/archive.h"
#include "core/units.h"

namespace ss {
namespace {

namespace fs = std::filesystem;

// 2 points x 2 seeds on the small cell, 400 steps each (the Python slim tests run it too).
SweepDef TinySweep() { return ReadSweepFile(std::string(STICKSLIP_SOURCE_DIR) + "/tests/data/tiny_sweep.json"); }

fs::path TestFolder() {
  return fs::temp_directory_path() / ("stickslip_archive_" + std::to_string(::getpid()) + "_" +
                                      ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

class ArchiveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    store_.CreateDirectory();
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // Runs a job and stores its file, as a worker does.
  RunStatistics Store(const JobDef& job) {
    const RunOutput out = RunJob(job);
    store_.Write(job, out, {"host", 0, "t0", "t1", "", ""}, sweep_.analysis);
    h5::File file = h5::File::OpenReadOnly(store_.PathOf(JobId(job)));
    return AnalyzeSeries(file.Root().OpenGroup("runs/" + JobId(job)), sweep_.analysis);
  }
  std::string ArchivePath() const { return (dir_ / "a.h5").string(); }

  fs::path dir_ = TestFolder();
  RunStore store_{(dir_ / "a.h5.runs").string()};
  SweepDef sweep_ = TinySweep();
};

TEST_F(ArchiveTest, HoldsThePlannedJobsTheConstantsAndPooledPdfs) {
  ASSERT_EQ(sweep_.jobs.size(), 4u);
  std::vector<RunStatistics> first_point;
  for (int i : {0, 1, 2}) {  // both seeds of the first point, one of the second
    const RunStatistics stats = Store(sweep_.jobs[i]);
    if (i < 2) first_point.push_back(stats);
  }
  Archive archive(ArchivePath(), store_, sweep_);
  archive.Synchronize(store_.StoredRuns());

  h5::File file = h5::File::OpenReadOnly(ArchivePath());
  const h5::Group root = file.Root();
  const h5::Group jobs = root.OpenGroup("campaign/jobs");
  const auto ids = jobs.ReadStrings("job_id"), texts = jobs.ReadStrings("job_json"),
             points = jobs.ReadStrings("point_id");
  ASSERT_EQ(ids.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(ids[i], JobId(sweep_.jobs[i]));
    EXPECT_EQ(texts[i], CanonicalJsonText(sweep_.jobs[i]));
    EXPECT_EQ(points[i], PointId(sweep_.jobs[i]));
  }
  EXPECT_EQ(points[0], points[1]) << "two seeds, one point";
  EXPECT_NE(points[1], points[2]);
  EXPECT_EQ(jobs.DatasetUnit("job_json"), "1");
  const h5::Group run = root.OpenGroup("runs/" + ids[0]);
  EXPECT_EQ(run.GetAttrString("job_json"), texts[0]);
  EXPECT_EQ(run.GetAttrString("point_id"), points[0]);
  EXPECT_EQ(run.GetAttrString("reason_code"), "none");

  const h5::Group constants = root.OpenGroup("constants");
  EXPECT_EQ(constants.ReadDoubles("drive_omega"), std::vector<double>{kDriveOmega});
  EXPECT_EQ(constants.DatasetUnit("spring_constant"), "m g d/rad");
  EXPECT_NEAR(constants.ReadDoubles("lab_force_unit")[0], 9.374e-3, 1e-6);  // N, m g = kappa / (K d)
  EXPECT_NEAR(constants.ReadDoubles("lab_drive_omega")[0], 0.1196, 1e-4);   // rad/s, the experiment's 0.119

  // Two rows (each point has a stored run); the first pools both seeds the way AggregateSeeds does.
  const h5::Group table = root.OpenGroup("campaign/table");
  EXPECT_EQ(table.ReadStrings("point_id"), (std::vector<std::string>{points[0], points[2]}));
  EXPECT_EQ(table.ReadStrings("point_json")[0], PointJsonText(sweep_.jobs[0]));
  EXPECT_EQ(table.DatasetDims("velocity_pdf"), (std::vector<std::uint64_t>{2, 12}));
  EXPECT_EQ(table.DatasetDims("force_pdf"), (std::vector<std::uint64_t>{2, 9}));
  const PointAggregate pooled = AggregateSeeds(first_point);
  const std::vector<double> velocity = table.ReadDoubles("velocity_pdf");
  EXPECT_EQ(std::vector<double>(velocity.begin(), velocity.begin() + 12), pooled.velocity_pdf.density);
  EXPECT_EQ(table.ReadDoubles("velocity_pdf_edges"), pooled.velocity_pdf.edges);
  EXPECT_EQ(table.ReadDoubles("force_pdf_edges"), pooled.force_pdf.edges);
  EXPECT_EQ(table.DatasetUnit("force_pdf"), "1/(m g)");
  EXPECT_EQ(table.ReadDoubles("n_done"), (std::vector<double>{2, 1}));
}

TEST_F(ArchiveTest, StoringRunsLeavesTheTableUntilComplete) {
  Store(sweep_.jobs[0]);
  Archive archive(ArchivePath(), store_, sweep_);
  EXPECT_NE(archive.Synchronize(store_.StoredRuns()).find("rebuilt"), std::string::npos);
  const auto n_done = [&] {
    h5::File file = h5::File::OpenReadOnly(ArchivePath());
    return file.Root().OpenGroup("campaign/table").ReadDoubles("n_done");
  };
  EXPECT_EQ(n_done(), std::vector<double>{1});
  for (int i : {1, 2, 3}) {
    Store(sweep_.jobs[i]);
    archive.Add({JobId(sweep_.jobs[i]), RunStatus::kDone});
  }
  EXPECT_EQ(n_done(), std::vector<double>{1}) << "Add rewrote the table";
  archive.Complete();
  EXPECT_EQ(n_done(), (std::vector<double>{2, 2}));
  // In step, with its table current: a new start checks it and writes nothing.
  const auto size = fs::file_size(ArchivePath());
  const auto mtime = fs::last_write_time(ArchivePath());
  Archive again(ArchivePath(), store_, sweep_);
  EXPECT_EQ(again.Synchronize(store_.StoredRuns()), "archive checked (4 stored runs)");
  again.Complete();
  EXPECT_EQ(fs::file_size(ArchivePath()), size);
  EXPECT_EQ(fs::last_write_time(ArchivePath()), mtime);
}

// A running campaign's readers (the figures) see its points at most table_interval late: a
// stored run rewrites the table once the interval has passed (here at once).
TEST_F(ArchiveTest, AStoredRunRewritesTheTableOnceItsIntervalHasPassed) {
  Store(sweep_.jobs[0]);
  Archive archive(ArchivePath(), store_, sweep_, 2.0, 0.0);
  archive.Synchronize(store_.StoredRuns());
  const auto n_done = [&] {
    h5::File file = h5::File::OpenReadOnly(ArchivePath());
    return file.Root().OpenGroup("campaign/table").ReadDoubles("n_done");
  };
  Store(sweep_.jobs[2]);
  archive.Add({JobId(sweep_.jobs[2]), RunStatus::kDone});
  EXPECT_EQ(n_done(), (std::vector<double>{1, 1}));
  Store(sweep_.jobs[1]);
  archive.Add({JobId(sweep_.jobs[1]), RunStatus::kDone});
  EXPECT_EQ(n_done(), (std::vector<double>{2, 1}));
  EXPECT_EQ(archive.Complete(), "");
  Archive again(ArchivePath(), store_, sweep_);
  EXPECT_EQ(again.Synchronize(store_.StoredRuns()), "archive checked (3 stored runs)");
}

TEST_F(ArchiveTest, AStaleTableIsRewrittenAtStartUp) {
  for (int i : {0, 1}) Store(sweep_.jobs[i]);
  {
    Archive archive(ArchivePath(), store_, sweep_);
    archive.Synchronize(store_.StoredRuns());
    Store(sweep_.jobs[2]);
    archive.Add({JobId(sweep_.jobs[2]), RunStatus::kDone});  // and killed before Complete
  }
  Archive restarted(ArchivePath(), store_, sweep_);
  EXPECT_EQ(restarted.Synchronize(store_.StoredRuns()), "archive checked (3 stored runs), table rewritten");
  h5::File file = h5::File::OpenReadOnly(ArchivePath());
  EXPECT_EQ(file.Root().OpenGroup("campaign/table").ReadDoubles("n_done"), (std::vector<double>{2, 1}));
}

// Found writing the mutation test: an archive whose run had a series of the wrong type passed the
// start-up check (its runs and statuses matched) and the campaign then exited 1 analysing it.
TEST_F(ArchiveTest, AnArchiveWhoseRunsCannotBeAnalysedIsRebuilt) {
  for (int i : {0, 1}) Store(sweep_.jobs[i]);
  Archive(ArchivePath(), store_, sweep_).Synchronize(store_.StoredRuns());
  const std::string series = "runs/" + JobId(sweep_.jobs[1]) + "/series";
  {
    h5::File file = h5::File::OpenReadWrite(ArchivePath());
    h5::Group group = file.Root().OpenGroup(series);
    group.Remove("time");
    group.WriteDataset("time", std::vector<std::string>{"not", "numbers"}, "sqrt(d/g)");
    file.Close();
  }
  Archive archive(ArchivePath(), store_, sweep_);
  EXPECT_NE(archive.Synchronize(store_.StoredRuns()).find("rebuilt from 2 stored runs"), std::string::npos);
  h5::File file = h5::File::OpenReadOnly(ArchivePath());
  EXPECT_EQ(file.Root().OpenGroup(series).ReadDoubles("time").size(), 41u);
}

// A run reused from a slim copy has no series: the table is built from its stored analysis,
// which must read back as the analysis of its series did.
TEST_F(ArchiveTest, AStoredAnalysisReadsBackAsTheSeriesAnalysis) {
  const RunStatistics analysed = Store(sweep_.jobs[0]);
  h5::File file = h5::File::OpenReadOnly(store_.PathOf(JobId(sweep_.jobs[0])));
  const RunStatistics read = ReadAnalysis(file.Root().OpenGroup("runs/" + JobId(sweep_.jobs[0])));
  const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  EXPECT_EQ(read.n_sticks, analysed.n_sticks);
  for (auto member :
       {&RunStatistics::mean_force, &RunStatistics::force_se, &RunStatistics::force_p10, &RunStatistics::force_p90,
        &RunStatistics::creep_velocity, &RunStatistics::waiting_time, &RunStatistics::creep_velocity_se,
        &RunStatistics::waiting_time_se, &RunStatistics::stuck_fraction, &RunStatistics::analysed_time})
    EXPECT_TRUE(same(read.*member, analysed.*member));
  EXPECT_EQ(read.force_se_converged, analysed.force_se_converged);
  EXPECT_EQ(read.few_sticks, analysed.few_sticks);
  EXPECT_EQ(read.analysed_samples, analysed.analysed_samples);
  ASSERT_EQ(read.sticks.size(), analysed.sticks.size());
  for (std::size_t i = 0; i < read.sticks.size(); ++i) {
    EXPECT_EQ(read.sticks[i].t_begin, analysed.sticks[i].t_begin);
    EXPECT_EQ(read.sticks[i].t_end, analysed.sticks[i].t_end);
  }
  for (const auto& [r, a] :
       {std::pair{&read.velocity_pdf, &analysed.velocity_pdf}, {&read.force_pdf, &analysed.force_pdf}}) {
    EXPECT_EQ(r->edges, a->edges);
    EXPECT_EQ(r->density, a->density);
    EXPECT_TRUE(same(r->outside_fraction, a->outside_fraction));
  }
}

// The constants are what the figures convert to lab units with: one changed in the archive is
// found at the next start, and the archive rebuilt with this build's.
TEST_F(ArchiveTest, AnArchiveWhoseConstantsChangedIsRebuilt) {
  Store(sweep_.jobs[0]);
  Archive(ArchivePath(), store_, sweep_).Synchronize(store_.StoredRuns());
  {
    h5::File file = h5::File::OpenReadWrite(ArchivePath());
    h5::Group constants = file.Root().OpenGroup("constants");
    constants.Remove("lab_force_unit");
    constants.WriteScalar("lab_force_unit", 2 * kLabForceUnit, "N");
    file.Close();
  }
  Archive archive(ArchivePath(), store_, sweep_);
  EXPECT_NE(archive.Synchronize(store_.StoredRuns()).find("rebuilt from 1 stored runs"), std::string::npos);
  h5::File file = h5::File::OpenReadOnly(ArchivePath());
  EXPECT_EQ(file.Root().OpenGroup("constants").ReadDoubles("lab_force_unit"), std::vector<double>{kLabForceUnit});
}

// The bug (found by tests/mutation_test.py): a run file whose values or types were changed still
// read back whole, was counted stored, and went into the archive as it was. Its content digest
// no longer matches: the job runs again, and an archive copy so changed is rebuilt.
TEST_F(ArchiveTest, ARunWhoseContentChangedIsRerunAndItsArchiveCopyRebuilt) {
  for (int i : {0, 1}) Store(sweep_.jobs[i]);
  Archive(ArchivePath(), store_, sweep_).Synchronize(store_.StoredRuns());
  const std::string id = JobId(sweep_.jobs[1]);
  const auto change_a_value = [&](const std::string& path) {
    h5::File file = h5::File::OpenReadWrite(path);
    h5::Group series = file.Root().OpenGroup("runs/" + id + "/series");
    std::vector<double> force = series.ReadDoubles("spring_force");
    force[5] += 1.0;
    series.Remove("spring_force");
    series.WriteDataset("spring_force", force, "m g");
    file.Close();
  };
  change_a_value(ArchivePath());
  Archive archive(ArchivePath(), store_, sweep_);
  EXPECT_NE(archive.Synchronize(store_.StoredRuns()).find("rebuilt from 2 stored runs"), std::string::npos);
  change_a_value(store_.PathOf(id));
  const std::vector<StoredRun> stored = store_.StoredRuns();
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].job_id, JobId(sweep_.jobs[0]));
}

// The bug (mutation seed 25636): a byte flipped in an archived run's group name made the
// campaign import that run as a file under the damaged name, beside the intact one.
TEST_F(ArchiveTest, AnArchivedRunUnderAnotherNameIsNotImported) {
  for (int i : {0, 1}) Store(sweep_.jobs[i]);
  Archive(ArchivePath(), store_, sweep_).Synchronize(store_.StoredRuns());
  const std::string renamed = JobId(sweep_.jobs[0]), kept = JobId(sweep_.jobs[1]);
  std::string damaged = renamed;
  damaged.back() = damaged.back() == '0' ? '1' : '0';
  const hid_t file = H5Fopen(ArchivePath().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(H5Lmove(file, ("runs/" + renamed).c_str(), file, ("runs/" + damaged).c_str(), H5P_DEFAULT, H5P_DEFAULT), 0);
  H5Fclose(file);
  fs::remove(store_.PathOf(renamed));
  fs::remove(store_.PathOf(kept));
  EXPECT_EQ(ImportArchive(ArchivePath(), store_, {}), 1u);
  const std::vector<StoredRun> stored = store_.StoredRuns();
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].job_id, kept);
  EXPECT_FALSE(fs::exists(store_.PathOf(damaged)));
}

// A reader's shared lock, as HDF5 takes it for a file opened read-only (flock on its own open
// file, so it holds against this process's own opens too).
class ReaderLock {
 public:
  explicit ReaderLock(const std::string& path) : fd_(::open(path.c_str(), O_RDONLY)) {
    EXPECT_EQ(::flock(fd_, LOCK_SH | LOCK_NB), 0);
  }
  ~ReaderLock() { ::close(fd_); }
  ino_t inode() const {
    struct stat st {};
    ::fstat(fd_, &st);
    return st.st_ino;
  }

 private:
  int fd_;
};

std::vector<std::string> ArchiveRuns(const std::string& path) {
  h5::File file = h5::File::OpenReadOnly(path);
  return file.Root().OpenGroup("runs").Children();
}

// The bug: a figure script or an h5py session holding the archive open made the master's next
// copy fail ("unable to lock file"), and the campaign ended with exit 1.
TEST_F(ArchiveTest, ARunWaitsWhileAReaderHoldsTheArchiveAndGoesInAfter) {
  Store(sweep_.jobs[0]);
  Archive archive(ArchivePath(), store_, sweep_, /*reader_wait_seconds=*/0);
  archive.Synchronize(store_.StoredRuns());
  {
    ReaderLock reader(ArchivePath());
    for (int i : {1, 2}) {
      Store(sweep_.jobs[i]);
      EXPECT_FALSE(archive.Add({JobId(sweep_.jobs[i]), RunStatus::kDone}));
    }
    EXPECT_EQ(archive.waiting(), 2u);
    EXPECT_EQ(ArchiveRuns(ArchivePath()).size(), 1u);  // the reader sees the archive unchanged
  }
  Store(sweep_.jobs[3]);
  EXPECT_TRUE(archive.Add({JobId(sweep_.jobs[3]), RunStatus::kDone}));  // and the two waiting ones
  EXPECT_EQ(archive.waiting(), 0u);
  EXPECT_EQ(archive.Complete(), "");
  EXPECT_EQ(ArchiveRuns(ArchivePath()).size(), 4u);
  Archive again(ArchivePath(), store_, sweep_);
  EXPECT_EQ(again.Synchronize(store_.StoredRuns()), "archive checked (4 stored runs)");
}

TEST_F(ArchiveTest, AtTheEndAReaderStillHoldingTheArchiveKeepsTheOldFile) {
  Store(sweep_.jobs[0]);
  Archive archive(ArchivePath(), store_, sweep_, /*reader_wait_seconds=*/0);
  archive.Synchronize(store_.StoredRuns());
  ReaderLock reader(ArchivePath());
  Store(sweep_.jobs[1]);
  EXPECT_FALSE(archive.Add({JobId(sweep_.jobs[1]), RunStatus::kDone}));
  EXPECT_NE(archive.Complete().find("a reader held the archive open"), std::string::npos);
  struct stat st {};
  ::stat(ArchivePath().c_str(), &st);
  EXPECT_NE(st.st_ino, reader.inode()) << "the archive was written in place under the reader";
  EXPECT_EQ(ArchiveRuns(ArchivePath()).size(), 2u);
  Archive again(ArchivePath(), store_, sweep_);
  EXPECT_EQ(again.Synchronize(store_.StoredRuns()), "archive checked (2 stored runs)");
}

// Found when campaigns begun before runs carried their point id and reason code were resumed:
// the archive held runs its readers refuse. They get both on their way into the archive.
TEST_F(ArchiveTest, RunsStoredBeforePointIdsGetThemInTheArchive) {
  Store(sweep_.jobs[0]);
  {
    h5::File file = h5::File::OpenReadWrite(store_.PathOf(JobId(sweep_.jobs[0])));
    h5::Group run = file.Root().OpenGroup("runs/" + JobId(sweep_.jobs[0]));
    run.RemoveAttr("point_id");
    run.RemoveAttr("reason_code");
    run.RemoveAttr("content_digest");  // nor had runs of then a digest
  }
  Archive archive(ArchivePath(), store_, sweep_);
  archive.Synchronize(store_.StoredRuns());
  h5::File file = h5::File::OpenReadOnly(ArchivePath());
  const h5::Group run = file.Root().OpenGroup("runs/" + JobId(sweep_.jobs[0]));
  EXPECT_EQ(run.GetAttrString("point_id"), PointId(sweep_.jobs[0]));
  EXPECT_EQ(run.GetAttrString("reason_code"), "none");
}

// Every dataset of a file's /campaign/table, by name, as text or numbers (NaN = NaN).
std::map<std::string, std::vector<std::string>> TableOf(const std::string& path) {
  h5::File file = h5::File::OpenReadOnly(path);
  const h5::Group table = file.Root().OpenGroup("campaign/table");
  std::map<std::string, std::vector<std::string>> columns;
  for (const std::string& name : table.Children()) {
    if (name == "point_id" || name == "point_json") {
      columns[name] = table.ReadStrings(name);
      continue;
    }
    for (double v : table.ReadDoubles(name)) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", v);
      columns[name].push_back(text);
    }
  }
  return columns;
}

// A slim copy copied its archive's table, so the copies committed before the table gained
// columns (force_p10_se, the per-statistic counts) never got them: re-slimming a copy gave the
// old table back. Its table is now built from its runs' stored analysis, as a campaign reusing
// them builds it: equal to the archive's, and whole even when the archive's table is older.
TEST_F(ArchiveTest, ASlimCopysTableIsBuiltFromItsRunsWithEveryCurrentColumn) {
  for (int i : {0, 1, 2}) Store(sweep_.jobs[i]);
  Archive archive(ArchivePath(), store_, sweep_);
  archive.Synchronize(store_.StoredRuns());
  const auto current = TableOf(ArchivePath());
  ASSERT_TRUE(current.count("mean_force_n") && current.count("force_p10_se"));
  {
    // The archive's table as one written before those columns.
    h5::File file = h5::File::OpenReadWrite(ArchivePath());
    h5::Group table = file.Root().OpenGroup("campaign/table");
    table.Remove("force_p10_se");
    table.Remove("mean_force_n");
  }
  const std::string slim = (dir_ / "slim.h5").string(), again = (dir_ / "again.h5").string();
  WriteSlimCopy(ArchivePath(), slim);
  EXPECT_EQ(TableOf(slim), current);
  WriteSlimCopy(slim, again);  // a copy of a copy, as the committed ones are refreshed
  EXPECT_EQ(TableOf(again), current);
  h5::File file = h5::File::OpenReadOnly(again);
  EXPECT_EQ(file.Root().GetAttrString("slim_of"), "slim.h5");
  EXPECT_TRUE(ContentDigestMatches(file.Root().OpenGroup("campaign")));
}

}  // namespace
}  // namespace ss
