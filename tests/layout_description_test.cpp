// The files the C++ code writes (a run file, an archive, its slim copy, a run imported from that
// copy, a checkpoint) hold exactly what campaign/format/layout.json describes: every group,
// dataset and attribute in them is described for their kind of file, with its type, rank and
// unit, and everything it calls required is there. And the readers refuse a file of a
// format_version the description does not list, by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "campaign/exec/reanalysis.h"
#include "campaign/format/checkpoint_file.h"
#include "campaign/format/format_version.h"
#include "campaign/format/run_file.h"
#include "campaign/format/slim_copy.h"
#include "campaign/spec/job_json.h"
#include "campaign/spec/sweep.h"
#include "campaign/store/archive.h"
#include "campaign/store/run_reuse.h"
#include "test_scenes.h"

namespace ss {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json Layout() {
  std::ifstream in(std::string(STICKSLIP_SOURCE_DIR) + "/campaign/format/layout.json");
  return json::parse(in);
}

// The layout's node for a path in the file: a run's group is /runs/{job_id}.
std::string Pattern(const std::string& path) {
  static const std::regex run("^/runs/[0-9a-f]{16}");
  return std::regex_replace(path, run, "/runs/{job_id}");
}

bool In(const json& node, const std::string& kind) {
  const json& kinds = node.at("in");
  return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

// Checks one file of `kind` against the current format's nodes; each problem is one line.
class LayoutCheck {
 public:
  LayoutCheck(const json& layout, std::string kind)
      : nodes_(layout.at("format_versions").at(std::to_string(kArchiveFormatVersion))),
        every_dataset_(layout.at("every_dataset_attributes")),
        kind_(std::move(kind)) {}

  std::vector<std::string> Check(const std::string& path) {
    problems_.clear();
    seen_.clear();
    h5::File file = h5::File::OpenReadOnly(path);
    h5::Group root = file.Root();
    Visit(root, "/", json::object());
    for (const auto& [pattern, node] : nodes_.items()) {
      if (!In(node, kind_) || !node.value("required", true)) continue;
      // Required where its group is: in every run group there is (unless that run has the
      // node's unless_attribute), in an optional group that is there.
      std::vector<std::string> concrete = {pattern};
      if (pattern.rfind("/runs/{job_id}", 0) == 0) {
        concrete.clear();
        if (!root.Has("runs")) continue;
        h5::Group runs = root.OpenGroup("runs");
        for (const std::string& id : runs.Children()) {
          const std::string unless = node.value("unless_attribute", "");
          if (unless.empty() || !runs.OpenGroup(id).HasAttr(unless))
            concrete.push_back("/runs/" + id + pattern.substr(14));
        }
      }
      for (const std::string& path : concrete) {
        const std::string parent = path.substr(0, std::max<std::size_t>(path.find_last_of('/'), 1));
        if (seen_.count(parent) && !seen_.count(path)) problems_.push_back(path + ": required, missing");
      }
    }
    return problems_;
  }

 private:
  void CheckAttributes(const h5::Group& parent, const std::string& name, const std::string& path, const json& node,
                       const json& job) {
    json described = node.value("attributes", json::object());
    if (node.at("kind") == "dataset") described.update(every_dataset_);
    std::vector<std::string> present;
    if (node.at("kind") == "group") {
      const h5::Group group = parent.OpenGroup(name.empty() ? "." : name);
      for (const std::string& attr : group.AttrNames()) {
        present.push_back(attr);
        if (!described.contains(attr)) {
          if (!(node.value("job_attributes", false) && job.contains(attr)))
            problems_.push_back(path + " @" + attr + ": not described");
          continue;
        }
        const json& spec = described[attr];
        if (spec.contains("in") && !In(spec, kind_)) problems_.push_back(path + " @" + attr + ": not in a " + kind_);
        if (group.AttrType(attr) != spec.at("type"))
          problems_.push_back(path + " @" + attr + ": " + group.AttrType(attr) + ", described " +
                              spec.at("type").dump());
      }
    } else {
      // A dataset's attributes: its unit (read through the wrapper) and those described.
      const std::string unit = parent.DatasetUnit(name);
      if (unit != node.at("unit"))
        problems_.push_back(path + ": unit " + unit + ", described " + node.at("unit").dump());
      present.push_back("unit");
      for (const auto& [attr, spec] : described.items())
        if (attr != "unit") present.push_back(attr);  // written through SetDatasetAttr only
    }
    for (const auto& [attr, spec] : described.items()) {
      if (spec.value("optional", false) || (spec.contains("in") && !In(spec, kind_))) continue;
      if (std::find(present.begin(), present.end(), attr) == present.end())
        problems_.push_back(path + " @" + attr + ": required, missing");
    }
  }

  // The description of the group or dataset at `path`, which is then seen; nullptr when none.
  const json* Described(const std::string& path) {
    seen_.insert(path);
    const std::string pattern = Pattern(path);
    if (!nodes_.contains(pattern)) {
      problems_.push_back(path + ": not described");
      return nullptr;
    }
    const json& node = nodes_[pattern];
    if (!In(node, kind_)) problems_.push_back(path + ": described, but not in a " + kind_);
    return &node;
  }

  void Visit(const h5::Group& group, const std::string& path, json job) {
    const json* described = Described(path);
    if (described == nullptr) return;
    const json& node = *described;
    if (group.HasAttr("job_json")) job = json::parse(group.GetAttrString("job_json"));
    CheckAttributes(group, "", path, node, job);
    for (const std::string& child : group.Children()) {
      const std::string child_path = (path == "/" ? "/" : path + "/") + child;
      if (group.IsGroup(child)) {
        Visit(group.OpenGroup(child), child_path, job);
        continue;
      }
      const json* child_described = Described(child_path);
      if (child_described == nullptr) continue;
      const json& spec = *child_described;
      if (group.DatasetType(child) != spec.at("type"))
        problems_.push_back(child_path + ": " + group.DatasetType(child) + ", described " + spec.at("type").dump());
      const std::vector<std::uint64_t> dims = group.DatasetDims(child);
      if (dims.size() != spec.at("rank").get<std::size_t>())
        problems_.push_back(child_path + ": rank " + std::to_string(dims.size()) + ", described " +
                            spec.at("rank").dump());
      else if (spec.contains("columns") && dims.back() != spec.at("columns").get<std::uint64_t>())
        problems_.push_back(child_path + ": " + std::to_string(dims.back()) + " columns, described " +
                            spec.at("columns").dump());
      CheckAttributes(group, child, child_path, spec, job);
    }
  }

  json nodes_, every_dataset_;
  std::string kind_;
  std::vector<std::string> problems_;
  std::set<std::string> seen_;
};

SweepDef TinySweep() {
  return ParseSweepText(R"({
    "name": "layout_test", "seeds": 2,
    "defaults": {"phi": 0.75, "mu_s_pb": 0.8, "steps": 600, "velocity_iterations": 10, "position_iterations": 5,
      "record_interval": 10, "snapshot_interval": 200,
      "cell": {"inner": {"radius": 4.0, "count": 32, "side": 0.682},
               "outer": {"radius": 10.0, "count": 80, "side": 0.683}, "intruder_orbit_radius": 7.0}},
    "grids": [{"mu_d_pb": [0.2]}],
    "analysis": {"skip_revolutions": 0, "min_stick_duration": 0.5, "velocity_bins": 12, "force_bins": 9}})");
}

class LayoutTest : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  // A campaign's archive of real (short) runs, as the master writes it.
  std::string WriteArchive() {
    const std::string path = (dir_ / "a.h5").string();
    RunStore store(path + ".runs");
    store.CreateDirectory();
    for (const JobDef& job : sweep_.jobs)
      store.Write(job, RunJob(job), {"host", 0, "t0", "t1", "", ""}, sweep_.analysis);
    Archive archive(path, store, sweep_);
    archive.Synchronize(store.StoredRuns());
    return path;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_ = fs::temp_directory_path() / ("stickslip_layout_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  SweepDef sweep_ = TinySweep();
  json layout_ = Layout();
};

std::string Lines(const std::vector<std::string>& problems) {
  std::string text;
  for (const std::string& p : problems) text += "\n  " + p;
  return text;
}

TEST_F(LayoutTest, EveryFileTheCodeWritesIsWhatTheDescriptionSays) {
  const std::string archive = WriteArchive();
  const std::string run_file = RunStore(archive + ".runs").PathOf(JobId(sweep_.jobs[0]));
  const std::string slim = Path("slim.h5");
  WriteSlimCopy(archive, slim);
  // A run taken from the slim copy, without its series, as `campaign --reuse` stores it.
  RunStore reused(Path("b.h5.runs"));
  reused.CreateDirectory();
  {
    h5::File copy = h5::File::OpenReadOnly(slim);
    ImportArchivedRun(copy.Root().OpenGroup("runs"), JobId(sweep_.jobs[1]), reused, "slim.h5");
  }
  const std::string checkpoint = Path("c.checkpoint.h5");
  {
    JobDef job = sweep_.jobs[0];
    job.method.save_interval = 300;
    RunLoop loop(job);
    RunHooks hooks;
    hooks.save_point = [&](const RunLoop& at) {
      WriteCheckpoint(checkpoint, job, at.State(), "this-build");
      return true;
    };
    loop.Advance(job.steps, hooks);
  }
  ASSERT_TRUE(fs::exists(checkpoint));
  const std::vector<std::pair<std::string, std::string>> files = {{run_file, "run_file"},
                                                                  {reused.PathOf(JobId(sweep_.jobs[1])), "run_file"},
                                                                  {archive, "archive"},
                                                                  {slim, "slim_copy"},
                                                                  {checkpoint, "checkpoint"}};
  for (const auto& [path, kind] : files) {
    LayoutCheck check(layout_, kind);
    const auto problems = check.Check(path);
    EXPECT_TRUE(problems.empty()) << path << " (" << kind << "):" << Lines(problems);
  }
  // The check sees what it should: a dataset or attribute the description lacks, or one missing.
  {
    h5::File file = h5::File::OpenReadWrite(slim);
    h5::Group root = file.Root();
    root.SetAttr("format_note", "undescribed");
    root.OpenGroup("constants").Remove("drive_omega");
    root.OpenGroup("runs/" + JobId(sweep_.jobs[0])).WriteDataset("extra", std::vector<double>{1.0}, "1");
  }
  const auto problems = LayoutCheck(layout_, "slim_copy").Check(slim);
  const std::string id = JobId(sweep_.jobs[0]);
  EXPECT_EQ(problems,
            (std::vector<std::string>{"/ @format_note: not described", "/runs/" + id + "/extra: not described",
                                      "/constants/drive_omega: required, missing"}))
      << Lines(problems);
}

TEST_F(LayoutTest, TheVersionsTheCodeWritesAndReadsAreTheDescribedOnes) {
  EXPECT_EQ(kArchiveFormatVersion, layout_.at("current_format_version").get<int>());
  EXPECT_EQ(ReadableFormatVersions(), layout_.at("readable_format_versions").get<std::vector<int>>());
  EXPECT_TRUE(layout_.at("format_versions").contains(std::to_string(kArchiveFormatVersion)));
  const std::string checkpoint = Path("c.checkpoint.h5");
  RunLoop loop(sweep_.jobs[0]);
  WriteCheckpoint(checkpoint, sweep_.jobs[0], loop.State(), "this-build");
  EXPECT_EQ(h5::File::OpenReadOnly(checkpoint).Root().GetAttrInt("checkpoint_format"),
            layout_.at("checkpoint_format").get<int>());
}

// Written today, read by nobody: a file of a newer format would have been misread. Now each
// reader refuses it, naming the file, the version found and the versions it reads.
TEST_F(LayoutTest, AFileOfAnUnknownFormatVersionIsRefusedByEveryReader) {
  const std::string archive = WriteArchive();
  const std::string bumped = Path("bumped.h5");
  fs::copy_file(archive, bumped);
  h5::File::OpenReadWrite(bumped).Root().SetAttr("format_version", 2);
  const std::string message = bumped +
                              " has format_version 2; this stickslip reads format_version 1 "
                              "(campaign/format/layout.json): read it with the stickslip that wrote it";
  const auto refused = [&](const std::function<void()>& read, const char* what) {
    try {
      read();
      ADD_FAILURE() << what << " read a format_version 2 file";
    } catch (const UnknownFormat& e) {
      EXPECT_EQ(e.what(), message) << what;
    }
  };
  refused([&] { KindOfStoredFile(bumped); }, "KindOfStoredFile (analyze)");
  refused([&] { WriteSlimCopy(bumped, Path("slim.h5")); }, "WriteSlimCopy");
  refused([&] { HoldsEveryJobDone(bumped, {}); }, "HoldsEveryJobDone");
  refused([&] { ReuseSources({bumped}); }, "ReuseSources (campaign --reuse)");
  RunStore store(archive + ".runs");
  refused([&] { Archive(bumped, store, sweep_).Synchronize(store.StoredRuns()); }, "Archive (campaign)");
  EXPECT_EQ(h5::File::OpenReadOnly(bumped).Root().GetAttrInt("format_version"), 2);  // not rebuilt over
  // A run file in a campaign's folder: refused, not taken for damage and run again.
  const std::string run = store.PathOf(JobId(sweep_.jobs[0]));
  h5::File::OpenReadWrite(run).Root().SetAttr("format_version", 7);
  try {
    store.StoredRuns();
    ADD_FAILURE() << "a format_version 7 run file was read";
  } catch (const UnknownFormat& e) {
    EXPECT_NE(std::string(e.what()).find(run + " has format_version 7;"), std::string::npos) << e.what();
  }
  h5::File::OpenReadWrite(run).Root().RemoveAttr("format_version");
  try {
    store.StoredRuns();
    ADD_FAILURE() << "a run file without format_version was read";
  } catch (const UnknownFormat& e) {
    EXPECT_NE(std::string(e.what()).find(run + " has no format_version;"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ss
