// Checkpoints on disk: a run stopped at a save point and resumed from its file ends bit for bit
// like the run never stopped; damaged checkpoints are reported and never used.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "campaign/exec/resumable_run.h"
#include "campaign/exec/stop_request.h"
#include "campaign/format/build_info.h"
#include "campaign/format/checkpoint_file.h"
#include "campaign/h5/h5file.h"
#include "test_scenes.h"

namespace ss {
namespace {

namespace fs = std::filesystem;

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("stickslip_ckpt_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    job_ = test::SmallJob(0.75, 31, 3000);
    job_.method.save_interval = 500;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs the job to its save point number `n` and leaves the state there on disk.
  RunState SaveAt(int n, const std::string& path) {
    RunLoop loop(job_);
    int seen = 0;
    RunState state;
    RunHooks hooks;
    hooks.save_point = [&](const RunLoop& at) {
      if (++seen < n) return false;
      state = at.State();
      WriteCheckpoint(path, job_, state, "an-earlier-build");
      return true;
    };
    loop.Advance(job_.steps, hooks);
    return state;
  }

  fs::path dir_;
  JobDef job_;
};

TEST_F(CheckpointTest, RoundTripIsExact) {
  const std::string path = dir_ / "a.checkpoint.h5";
  const RunState saved = SaveAt(2, path);
  std::string problem;
  const auto read = ReadCheckpoint(path, job_, &problem);
  ASSERT_TRUE(read) << problem;
  EXPECT_EQ(read->world.step, 1000);
  EXPECT_EQ(read->world.theta_intruder, saved.world.theta_intruder);
  ASSERT_EQ(read->world.grains.size(), saved.world.grains.size());
  for (std::size_t i = 0; i < saved.world.grains.size(); ++i) {
    EXPECT_EQ(read->world.grains[i].x, saved.world.grains[i].x);
    EXPECT_EQ(read->world.grains[i].vy, saved.world.grains[i].vy);
    EXPECT_EQ(read->world.grains[i].omega, saved.world.grains[i].omega);
  }
  EXPECT_EQ(read->series.kinetic_energy, saved.series.kinetic_energy);
  EXPECT_EQ(read->series.contacts, saved.series.contacts);
  // The solver's warm start goes through the file too (core/warm_start.h).
  ASSERT_FALSE(saved.world.contacts.empty());
  ASSERT_EQ(read->world.contacts.size(), saved.world.contacts.size());
  for (std::size_t i = 0; i < saved.world.contacts.size(); ++i) {
    const ContactImpulse &r = read->world.contacts[i], &s = saved.world.contacts[i];
    EXPECT_EQ(r.fixture_a, s.fixture_a);
    EXPECT_EQ(r.fixture_b, s.fixture_b);
    EXPECT_EQ(r.points, s.points);
    EXPECT_EQ(r.id[0], s.id[0]);
    EXPECT_EQ(r.normal[0], s.normal[0]);
    EXPECT_EQ(r.tangent[0], s.tangent[0]);
  }
  ASSERT_EQ(saved.world.joint_impulses.size(), 3u);  // the intruder's hold
  EXPECT_EQ(read->world.joint_impulses, saved.world.joint_impulses);
}

TEST_F(CheckpointTest, ResumedFromFileAtEverySavePointIsBitIdentical) {
  const RunOutput whole = RunJob(job_);
  for (int n : {1, 3, 5}) {
    const std::string path = dir_ / ("r" + std::to_string(n) + ".checkpoint.h5");
    SaveAt(n, path);
    ResumableRunDef def;
    def.checkpoint_path = path;
    std::string log;
    def.log = [&](const std::string& line) { log += line + "\n"; };
    std::vector<std::int64_t> reported;
    def.progress = [&](const RunProgress& p) { reported.push_back(p.step); };
    const auto out = RunResumable(job_, def);
    ASSERT_TRUE(out);
    EXPECT_NE(log.find("resuming from the checkpoint at step " + std::to_string(500 * n)), std::string::npos) << log;
    ASSERT_FALSE(reported.empty());
    EXPECT_EQ(reported.front(), 500 * n);  // where it starts, reported first (the time left)
    EXPECT_EQ(out->series.theta_intruder, whole.series.theta_intruder) << "save point " << n;
    EXPECT_EQ(out->series.spring_force, whole.series.spring_force);
    EXPECT_EQ(out->series.kinetic_energy, whole.series.kinetic_energy);
  }
}

void Truncate(const std::string& path, double fraction) {
  fs::resize_file(path, static_cast<std::uintmax_t>(fs::file_size(path) * fraction));
}

// The bug: a save renamed the checkpoint to .prev before it renamed the new one in, so a reader
// beside the campaign (a status, a copy of the run folder) could find the job with none.
TEST_F(CheckpointTest, ASaveNeverLeavesTheCheckpointsNameMissing) {
  const std::string path = dir_ / "n.checkpoint.h5";
  const RunState state = SaveAt(1, path);
  std::atomic<bool> saving{true};
  std::atomic<long> looks{0}, missing{0};
  std::thread reader([&] {
    while (saving) {
      ++looks;
      if (::access(path.c_str(), F_OK) != 0) ++missing;
    }
  });
  for (int i = 0; i < 50; ++i) WriteCheckpoint(path, job_, state, "this-build");
  saving = false;
  reader.join();
  EXPECT_EQ(missing, 0) << "of " << looks << " looks";
  EXPECT_GT(looks, 50);
  std::string problem;
  EXPECT_TRUE(ReadCheckpoint(path + ".prev", job_, &problem)) << problem;  // the one before, whole
  EXPECT_EQ(fs::hard_link_count(path + ".prev"), 1u);                      // not the same file as the checkpoint
}

TEST_F(CheckpointTest, DamagedCheckpointFallsBackToThePreviousOne) {
  const std::string path = dir_ / "d.checkpoint.h5";
  SaveAt(1, path);
  // A second checkpoint, written after the first, pushes it to .prev.
  fs::copy_file(path, path + ".first");
  SaveAt(3, path);
  ASSERT_TRUE(fs::exists(path + ".prev"));
  Truncate(path, 0.5);
  ResumableRunDef def;
  def.checkpoint_path = path;
  std::string log;
  def.log = [&](const std::string& line) { log += line + "\n"; };
  // .prev is the first checkpoint (step 500), byte for byte.
  std::ifstream prev(path + ".prev", std::ios::binary), first(path + ".first", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(prev), {}),
            std::string(std::istreambuf_iterator<char>(first), {}));
  def.checkpoint_seconds = 1e9;  // no save on the way: what it leaves is what it found
  const auto out = RunResumable(job_, def);
  ASSERT_TRUE(out);
  EXPECT_NE(log.find("damaged or truncated"), std::string::npos) << log;
  // It resumed from .prev's step, not from the start (which would give the same result).
  EXPECT_NE(log.find("resuming from the checkpoint at step 500, computed so far by build an-earlier-build"),
            std::string::npos)
      << log;
  EXPECT_EQ(out->series.theta_intruder, RunJob(job_).series.theta_intruder);
  // The damaged file is gone, so the next save cannot rotate it over the good .prev.
  EXPECT_FALSE(fs::exists(path));
  std::ifstream kept(path + ".prev", std::ios::binary), first_again(path + ".first", std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kept), {}),
            std::string(std::istreambuf_iterator<char>(first_again), {}));
}

// The bug: HDF5's file format checksums nothing, so one changed grain coordinate read back
// without complaint and the run resumed from a state it never had. The state digest refuses it.
TEST_F(CheckpointTest, AChangedValueIsFoundByTheDigestAndNeverResumedFrom) {
  const std::string path = dir_ / "v.checkpoint.h5";
  SaveAt(2, path);
  std::string problem;
  ASSERT_TRUE(ReadCheckpoint(path, job_, &problem)) << problem;
  {
    h5::File file = h5::File::OpenReadWrite(path);
    h5::Group root = file.Root();
    std::vector<float> grains = root.ReadFloats("grains");
    const auto dims = root.DatasetDims("grains");
    grains[6 * 7] = std::nextafter(grains[6 * 7], 1e9f);  // grain 7's x, by one ulp
    root.Remove("grains");
    root.WriteDataset("grains", grains, "d, rad, d/sqrt(d/g), rad/sqrt(d/g)", dims);
    file.Close();
  }
  EXPECT_FALSE(ReadCheckpoint(path, job_, &problem));
  EXPECT_NE(problem.find("does not match its state digest"), std::string::npos) << problem;
}

TEST_F(CheckpointTest, GarbageAndForeignCheckpointsAreNeverUsed) {
  const std::string path = dir_ / "g.checkpoint.h5";
  { std::ofstream(path) << "not an hdf5 file at all"; }
  std::string problem;
  EXPECT_FALSE(ReadCheckpoint(path, job_, &problem));
  EXPECT_NE(problem.find("damaged"), std::string::npos);
  SaveAt(1, path);
  JobDef other = job_;
  other.seed = 99;
  EXPECT_FALSE(ReadCheckpoint(path, other, &problem));
  EXPECT_NE(problem.find("another job"), std::string::npos);
  // With nothing usable the run starts over, and still ends exactly as an uninterrupted run.
  ResumableRunDef def;
  def.checkpoint_path = path;
  const auto out = RunResumable(other, def);
  ASSERT_TRUE(out);
  EXPECT_EQ(out->series.kinetic_energy, RunJob(other).series.kinetic_energy);
}

// A run resumed with another binary (a campaign rebuilt between sessions) names both builds, in
// its checkpoints and in its result; one run by a single build names that one.
TEST_F(CheckpointTest, AResumedRunNamesEveryBuildThatComputedIt) {
  const std::string path = dir_ / "b.checkpoint.h5";
  SaveAt(1, path);
  EXPECT_EQ(ReadCheckpointBuilds(path), "an-earlier-build");
  ResumableRunDef def;
  def.checkpoint_path = path;
  def.checkpoint_seconds = 1e9;
  std::string log;
  def.log = [&](const std::string& line) { log += line + "\n"; };
  RequestStop();  // stops at the next save point, saving its state there
  EXPECT_FALSE(RunResumable(job_, def).has_value());
  ClearStopRequests();
  EXPECT_NE(log.find("computed so far by build an-earlier-build, with build " + GitCommit()), std::string::npos) << log;
  EXPECT_EQ(ReadCheckpointBuilds(path), "an-earlier-build " + GitCommit());
  std::string builds;
  ASSERT_TRUE(RunResumable(job_, def, &builds));
  EXPECT_EQ(builds, "an-earlier-build " + GitCommit());  // this build once, though it ran twice
  RemoveCheckpoints(path);
  ASSERT_TRUE(RunResumable(job_, def, &builds));
  EXPECT_EQ(builds, GitCommit());
}

TEST_F(CheckpointTest, StopRequestStopsAtTheNextSavePointWithItsStateSaved) {
  const std::string path = dir_ / "s.checkpoint.h5";
  ResumableRunDef def;
  def.checkpoint_path = path;
  def.checkpoint_seconds = 1e9;  // only the stop request makes it save
  RequestStop();
  const bool finished = RunResumable(job_, def).has_value();
  ClearStopRequests();
  EXPECT_FALSE(finished);
  std::string problem;
  const auto saved = ReadCheckpoint(path, job_, &problem);
  ASSERT_TRUE(saved) << problem;
  EXPECT_EQ(saved->world.step, 500);
}

}  // namespace
}  // namespace ss
