// Tests for the HDF5 wrapper (campaign/h5file.h): round trips, errors, damaged files, and that
// the files are what h5py and h5dump expect.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "campaign/h5/h5_check_process.h"
#include "campaign/h5/h5file.h"

namespace fs = std::filesystem;
namespace detail = ss::h5::detail;
using ss::h5::File;
using ss::h5::FileLocked;
using ss::h5::Group;
using ss::h5::IsReadableHdf5;

namespace {

class H5FileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    m_dir = fs::path("/tmp") / ("stickslip_h5file_" + std::string(name) + "_" + std::to_string(getpid()));
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }

  void TearDown() override {
    if (!HasFailure()) {
      fs::remove_all(m_dir);  // kept on failure, to look at
    }
  }

  std::string PathFor(const std::string& name) const { return (m_dir / name).string(); }

  fs::path m_dir;
};

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs a shell command; returns its exit code, or -1 if it did not exit normally.
int RunShell(const std::string& command) {
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A file of a few MB in several groups, so that cutting it anywhere is likely to hit data.
void WriteLargeFile(const std::string& path) {
  File file = File::Create(path);
  Group root = file.Root();
  root.SetAttr("software", "stickslip");
  Group runs = root.CreateGroup("runs");
  for (int run = 0; run < 4; ++run) {
    Group group = runs.CreateGroup("run" + std::to_string(run));
    group.SetAttr("seed", run);
    std::vector<double> angle(150000);
    for (std::size_t i = 0; i < angle.size(); ++i) {
      angle[i] = 0.001 * double(i) + run;
    }
    group.WriteDataset("angle", angle, "rad");
    group.WriteDataset("steps", std::vector<std::int64_t>(20000, run), "1");
  }
  file.Close();
}

void CopyPrefix(const std::string& from, const std::string& to, std::uintmax_t bytes) {
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  fs::resize_file(to, bytes);
}

TEST_F(H5FileTest, AttributesRoundTripEveryType) {
  const std::string path = PathFor("attrs.h5");
  const std::string longText(100000, 'x');  // a sweep spec can pass the 64 KiB attribute limit
  {
    File file = File::Create(path);
    Group root = file.Root();
    root.SetAttr("dt", 0.1 + M_PI);
    root.SetAttr("steps", std::int64_t(1) << 40);
    root.SetAttr("offset", std::int64_t(-7));
    root.SetAttr("rank", -3);
    root.SetAttr("name", std::string("\u00b5_d \u2713"));  // UTF-8
    root.SetAttr("literal", "a literal");
    root.SetAttr("empty", "");
    root.SetAttr("spec", longText);
    file.Close();
  }
  File file = File::OpenReadOnly(path);
  Group root = file.Root();
  EXPECT_EQ(root.GetAttrDouble("dt"), 0.1 + M_PI);
  EXPECT_EQ(root.GetAttrInt("steps"), std::int64_t(1) << 40);
  EXPECT_EQ(root.GetAttrInt("offset"), -7);
  EXPECT_EQ(root.GetAttrInt("rank"), -3);
  EXPECT_EQ(root.GetAttrString("name"), "\u00b5_d \u2713");
  EXPECT_EQ(root.GetAttrString("literal"), "a literal");
  EXPECT_EQ(root.GetAttrString("empty"), "");
  EXPECT_EQ(root.GetAttrString("spec"), longText);
  EXPECT_EQ(root.GetAttrDouble("rank"), -3.0);  // integers convert to double
  EXPECT_TRUE(root.HasAttr("dt"));
  EXPECT_FALSE(root.HasAttr("missing"));
  EXPECT_EQ(root.AttrNames(),
            (std::vector<std::string>{"dt", "empty", "literal", "name", "offset", "rank", "spec", "steps"}));
}

TEST_F(H5FileTest, AttributeReadsRefuseTheWrongKind) {
  File file = File::Create(PathFor("kinds.h5"));
  Group root = file.Root();
  root.SetAttr("dt", 2.5);
  root.SetAttr("name", "text");
  EXPECT_THROW(root.GetAttrInt("dt"), std::runtime_error);  // would truncate to 2
  EXPECT_THROW(root.GetAttrDouble("name"), std::runtime_error);
  EXPECT_THROW(root.GetAttrString("dt"), std::runtime_error);
  EXPECT_THROW(root.GetAttrDouble("missing"), std::runtime_error);
  EXPECT_THROW(root.SetAttr("bad", std::string("a\0b", 3)), std::invalid_argument);
}

TEST_F(H5FileTest, SettingAnAttributeAgainReplacesValueAndType) {
  const std::string path = PathFor("overwrite.h5");
  {
    File file = File::Create(path);
    Group root = file.Root();
    root.SetAttr("status", "running");
    root.SetAttr("status", "done");
    root.SetAttr("x", 1.5);
    root.SetAttr("x", "now a string");
    root.SetAttr("x", 7);
    EXPECT_EQ(root.GetAttrString("status"), "done");
    file.Close();
  }
  File file = File::OpenReadWrite(path);
  Group root = file.Root();
  EXPECT_EQ(root.GetAttrString("status"), "done");
  EXPECT_EQ(root.GetAttrInt("x"), 7);
  EXPECT_EQ(root.AttrNames(), (std::vector<std::string>{"status", "x"}));
  root.SetAttr("status", "failed");  // in a reopened file too
  EXPECT_EQ(root.GetAttrString("status"), "failed");
}

TEST_F(H5FileTest, DatasetsRoundTripEveryTypeShapeAndUnit) {
  const std::string path = PathFor("data.h5");
  const std::vector<double> doubles = {0.1, -2.5, 1e-300, M_PI};
  const std::vector<float> floats = {1.f, 2.f, 3.f, 4.f, 5.f, 6.5f};
  const std::vector<std::int64_t> int64s = {std::numeric_limits<std::int64_t>::min(), 0,
                                            std::numeric_limits<std::int64_t>::max()};
  std::vector<std::int32_t> int32s(12);
  for (int i = 0; i < 12; ++i) {
    int32s[std::size_t(i)] = i * 1000 - 5000;
  }
  {
    File file = File::Create(path);
    Group run = file.Root().CreateGroup("run");
    run.WriteDataset("angle", doubles, "rad");
    run.WriteDataset("force", floats, "m g", {2, 3});
    run.WriteDataset("step", int64s, "1");
    run.WriteDataset("cells", int32s, "", {3, 2, 2});
    run.WriteDataset("none", std::vector<double>{}, "d");
    run.WriteDataset("noRows", std::vector<std::int32_t>{}, "1", {0, 4});
    file.Close();
  }
  File file = File::OpenReadOnly(path);
  Group run = file.Root().OpenGroup("run");
  EXPECT_EQ(run.ReadDoubles("angle"), doubles);
  EXPECT_EQ(run.ReadFloats("force"), floats);
  EXPECT_EQ(run.ReadInt64s("step"), int64s);
  EXPECT_EQ(run.ReadInt32s("cells"), int32s);
  EXPECT_TRUE(run.ReadDoubles("none").empty());
  EXPECT_TRUE(run.ReadInt32s("noRows").empty());

  using Dims = std::vector<std::uint64_t>;
  EXPECT_EQ(run.DatasetDims("angle"), Dims{4});
  EXPECT_EQ(run.DatasetDims("force"), (Dims{2, 3}));
  EXPECT_EQ(run.DatasetDims("cells"), (Dims{3, 2, 2}));
  EXPECT_EQ(run.DatasetDims("none"), Dims{0});
  EXPECT_EQ(run.DatasetDims("noRows"), (Dims{0, 4}));

  EXPECT_EQ(run.DatasetUnit("angle"), "rad");
  EXPECT_EQ(run.DatasetUnit("force"), "m g");
  EXPECT_EQ(run.DatasetUnit("cells"), "");
  EXPECT_EQ(run.DatasetUnit("none"), "d");
}

TEST_F(H5FileTest, StringScalarAndCompressedDatasetsRoundTrip) {
  const std::string path = PathFor("more.h5");
  std::vector<double> series(100000);
  for (std::size_t i = 0; i < series.size(); ++i) {
    series[i] = 0.001 * double(i);  // regular, like time and theta_drive: deflates well
  }
  const std::vector<std::string> texts = {"0c6f8d04ec5aaa12", "{\"phi\":0.7}", "", "\u00b5 and more"};
  {
    File file = File::Create(path);
    Group root = file.Root();
    root.WriteDataset("plain", series, "sqrt(d/g)");
    root.WriteDataset("packed", series, "sqrt(d/g)", {}, ss::h5::Storage::kCompressed);
    root.WriteDataset("packed_2d", std::vector<float>(6, 1.5f), "d", {3, 2}, ss::h5::Storage::kCompressed);
    root.WriteDataset("empty", std::vector<double>{}, "1", {}, ss::h5::Storage::kCompressed);
    root.WriteDataset("texts", texts, "1");
    root.WriteScalar("omega", 0.00432, "rad/sqrt(d/g)");
    EXPECT_THROW(root.WriteDataset("nul", std::vector<std::string>{std::string("a\0b", 3)}, "1"),
                 std::invalid_argument);
    file.Close();
  }
  File file = File::OpenReadOnly(path);
  Group root = file.Root();
  EXPECT_EQ(root.ReadDoubles("packed"), series);
  EXPECT_EQ(root.ReadFloats("packed_2d"), std::vector<float>(6, 1.5f));
  EXPECT_EQ(root.DatasetDims("packed_2d"), (std::vector<std::uint64_t>{3, 2}));
  EXPECT_TRUE(root.ReadDoubles("empty").empty());
  EXPECT_EQ(root.ReadStrings("texts"), texts);
  EXPECT_EQ(root.DatasetUnit("texts"), "1");
  EXPECT_EQ(root.ReadDoubles("omega"), std::vector<double>{0.00432});
  EXPECT_EQ(root.DatasetUnit("omega"), "rad/sqrt(d/g)");
  EXPECT_THROW(root.ReadStrings("plain"), std::runtime_error);
  file.Close();
  EXPECT_TRUE(IsReadableHdf5(path));
  // The compressed copy really is compressed: h5dump names the filters, and the file holds
  // far less than two plain copies.
  EXPECT_EQ(RunShell("h5dump -p -H -d /packed " + path + " | grep -q SHUFFLE"), 0);
  EXPECT_EQ(RunShell("h5dump -p -H -d /packed " + path + " | grep -q DEFLATE"), 0);
  EXPECT_LT(fs::file_size(path), 1.5 * sizeof(double) * series.size());
}

TEST_F(H5FileTest, ReadingConvertsTypesButNeverClampsOrTruncates) {
  File file = File::Create(PathFor("convert.h5"));
  Group root = file.Root();
  const double inf = std::numeric_limits<double>::infinity();
  root.WriteDataset("small", std::vector<std::int32_t>{-2, 0, 7}, "1");
  root.WriteDataset("big", std::vector<std::int64_t>{1, std::int64_t(1) << 40}, "1");
  root.WriteDataset("special", std::vector<double>{0.1, inf, -inf, std::nan("")}, "1");
  root.WriteDataset("huge", std::vector<double>{1.0, 1e300}, "1");

  EXPECT_EQ(root.ReadInt64s("small"), (std::vector<std::int64_t>{-2, 0, 7}));
  EXPECT_EQ(root.ReadDoubles("small"), (std::vector<double>{-2.0, 0.0, 7.0}));
  EXPECT_EQ(root.ReadInt64s("big"), (std::vector<std::int64_t>{1, std::int64_t(1) << 40}));
  EXPECT_THROW(root.ReadInt32s("big"), std::runtime_error);  // HDF5 alone clamps to INT32_MAX

  const std::vector<float> special = root.ReadFloats("special");
  ASSERT_EQ(special.size(), 4u);
  EXPECT_EQ(special[0], 0.1f);
  EXPECT_EQ(special[1], std::numeric_limits<float>::infinity());
  EXPECT_EQ(special[2], -std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(special[3]));
  EXPECT_THROW(root.ReadFloats("huge"), std::runtime_error);     // HDF5 alone gives inf
  EXPECT_THROW(root.ReadInt64s("special"), std::runtime_error);  // would truncate
}

TEST_F(H5FileTest, WritingBadDimsOrAnExistingNameThrows) {
  File file = File::Create(PathFor("bad.h5"));
  Group root = file.Root();
  EXPECT_THROW(root.WriteDataset("x", std::vector<double>{1, 2, 3}, "1", {2, 2}), std::invalid_argument);
  EXPECT_FALSE(root.Has("x"));
  root.WriteDataset("x", std::vector<double>{1, 2, 3}, "1", {3});
  EXPECT_THROW(root.WriteDataset("x", std::vector<double>{4}, "1"), std::runtime_error);
  EXPECT_EQ(root.ReadDoubles("x"), (std::vector<double>{1, 2, 3}));
  EXPECT_THROW(root.ReadDoubles("missing"), std::runtime_error);
}

TEST_F(H5FileTest, HasChildrenAndRemove) {
  const std::string path = PathFor("tree.h5");
  {
    File file = File::Create(path);
    Group root = file.Root();
    Group runs = root.CreateGroup("runs");
    runs.CreateGroup("zeta");
    runs.CreateGroup("alpha").CreateGroup("inner");
    runs.WriteDataset("mid", std::vector<double>{1}, "1");
    file.Close();
  }
  File file = File::OpenReadWrite(path);
  Group root = file.Root();
  EXPECT_TRUE(root.Has("runs"));
  EXPECT_TRUE(root.Has("runs/alpha/inner"));
  EXPECT_TRUE(root.Has("/runs/alpha"));
  EXPECT_FALSE(root.Has("runs/beta"));
  EXPECT_FALSE(root.Has("nowhere/at/all"));  // missing intermediate groups: false, no throw
  EXPECT_FALSE(root.Has("runs/mid/below"));  // an intermediate dataset: false, no throw
  EXPECT_FALSE(root.Has(""));
  EXPECT_EQ(root.Children(), std::vector<std::string>{"runs"});

  Group runs = root.OpenGroup("runs");
  EXPECT_EQ(runs.Path(), "/runs");
  EXPECT_EQ(runs.Children(), (std::vector<std::string>{"alpha", "mid", "zeta"}));
  EXPECT_TRUE(runs.Has("alpha/inner"));
  EXPECT_TRUE(runs.OpenGroup("alpha").Children() == std::vector<std::string>{"inner"});

  runs.Remove("alpha");
  runs.Remove("mid");
  EXPECT_FALSE(root.Has("runs/alpha/inner"));
  EXPECT_EQ(runs.Children(), std::vector<std::string>{"zeta"});
  EXPECT_THROW(runs.Remove("alpha"), std::runtime_error);
  EXPECT_THROW(runs.OpenGroup("alpha"), std::runtime_error);
  EXPECT_THROW(runs.CreateGroup("zeta"), std::runtime_error);
  file.Close();

  // A real failure is an error, not a "no": `runs` belongs to a closed file now.
  EXPECT_THROW(runs.Has("zeta"), std::runtime_error);

  File reopened = File::OpenReadOnly(path);
  EXPECT_EQ(reopened.Root().OpenGroup("runs").Children(), std::vector<std::string>{"zeta"});
}

TEST_F(H5FileTest, OpeningAMissingFileThrowsNamingThePath) {
  const std::string path = PathFor("missing.h5");
  for (auto open : {&File::OpenReadOnly, &File::OpenReadWrite}) {
    try {
      open(path, 0);
      ADD_FAILURE() << "opened a missing file";
    } catch (const std::runtime_error& error) {
      EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
    }
  }
  const std::string noDir = PathFor("no/such/dir.h5");
  try {
    File::Create(noDir);
    ADD_FAILURE() << "created a file in a missing folder";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(noDir), std::string::npos) << error.what();
  }
}

// HDF5 locks what it opens (flock): a writer takes it exclusively, a reader shared. Opening a
// file so held is a FileLocked, which a campaign's master and readers wait on or work around.
TEST_F(H5FileTest, AFileAnotherProcessHoldsIsFileLockedNotDamaged) {
  const std::string path = PathFor("held.h5");
  File::Create(path).Close();
  const int writer = ::open(path.c_str(), O_RDONLY);
  ASSERT_EQ(::flock(writer, LOCK_EX | LOCK_NB), 0);
  for (auto open : {&File::OpenReadOnly, &File::OpenReadWrite}) {
    try {
      open(path, 0);
      ADD_FAILURE() << "opened a file held for writing";
    } catch (const FileLocked& error) {
      EXPECT_NE(std::string(error.what()).find("another process has it open"), std::string::npos) << error.what();
    }
  }
  ::flock(writer, LOCK_UN);
  ASSERT_EQ(::flock(writer, LOCK_SH | LOCK_NB), 0);  // now a reader
  EXPECT_NO_THROW(File::OpenReadOnly(path, 0));
  EXPECT_THROW(File::OpenReadWrite(path, 0), FileLocked);
  ::close(writer);
  EXPECT_NO_THROW(File::OpenReadWrite(path, 0));
}

TEST_F(H5FileTest, ErrorsPrintNothing) {
  // HDF5 prints its error stack to stderr unless told not to; errors must be exceptions only.
  const std::string garbage = PathFor("garbage.h5");
  std::ofstream(garbage) << "not an HDF5 file";
  ::testing::internal::CaptureStderr();
  EXPECT_THROW(File::OpenReadOnly(PathFor("missing.h5")), std::runtime_error);
  EXPECT_THROW(File::OpenReadOnly(garbage), std::runtime_error);
  EXPECT_FALSE(IsReadableHdf5(garbage));
  File file = File::Create(PathFor("ok.h5"));
  EXPECT_THROW(file.Root().OpenGroup("missing"), std::runtime_error);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST_F(H5FileTest, CloseClosesGroupsStillOpen) {
  const std::string path = PathFor("close.h5");
  File file = File::Create(path);
  Group runs = file.Root().CreateGroup("runs");
  File moved = std::move(file);
  EXPECT_FALSE(file.IsOpen());
  runs.WriteDataset("x", std::vector<double>{1, 2}, "d");
  moved.Close();
  // The file is complete on disk although `runs` was never closed.
  EXPECT_TRUE(IsReadableHdf5(path));
  EXPECT_EQ(File::OpenReadOnly(path).Root().OpenGroup("runs").ReadDoubles("x"), (std::vector<double>{1, 2}));
  EXPECT_THROW(runs.Children(), std::runtime_error);
}

// IsReadableHdf5 remembers a file it found unreadable, as that version of the file: asked again
// it answers the same (a campaign asks three times about its archive before rebuilding it, and
// a file HDF5 spins on costs the whole time limit each time), and once the file is written it
// checks the new bytes.
TEST_F(H5FileTest, AnUnreadableFileIsCheckedAgainOnceItIsWritten) {
  const std::string path = PathFor("rewritten.h5");
  std::ofstream(path) << "not an HDF5 file";
  EXPECT_FALSE(IsReadableHdf5(path));
  EXPECT_FALSE(IsReadableHdf5(path));  // the same version: the same answer
  { File::Create(path).Root().WriteDataset("x", std::vector<double>{1, 2}, "d"); }
  EXPECT_TRUE(IsReadableHdf5(path));
  std::ofstream(path) << "not an HDF5 file";  // damaged again, in place
  EXPECT_FALSE(IsReadableHdf5(path));
  fs::remove(path);
  EXPECT_FALSE(IsReadableHdf5(path));
  { File::Create(path).Root().WriteDataset("x", std::vector<double>{1, 2}, "d"); }
  EXPECT_TRUE(IsReadableHdf5(path));  // a new file where the damaged one was
}

TEST_F(H5FileTest, IsReadableHdf5RejectsMissingEmptyGarbageAndTruncatedFiles) {
  EXPECT_FALSE(IsReadableHdf5(PathFor("missing.h5")));

  const std::string empty = PathFor("empty.h5");
  std::ofstream(empty).close();
  EXPECT_FALSE(IsReadableHdf5(empty));

  std::mt19937 random(12345);
  const std::string garbage = PathFor("garbage.h5");
  {
    std::ofstream out(garbage, std::ios::binary);
    for (int i = 0; i < 65536; ++i) {
      out.put(char(random() & 0xff));
    }
  }
  EXPECT_FALSE(IsReadableHdf5(garbage));

  const std::string fakeHeader = PathFor("fake_header.h5");  // HDF5's signature, then garbage
  {
    std::ofstream out(fakeHeader, std::ios::binary);
    out << "\x89HDF\r\n\x1a\n";
    for (int i = 0; i < 4096; ++i) {
      out.put(char(random() & 0xff));
    }
  }
  EXPECT_FALSE(IsReadableHdf5(fakeHeader));

  const std::string intact = PathFor("intact.h5");
  WriteLargeFile(intact);
  const std::uintmax_t size = fs::file_size(intact);
  ASSERT_GT(size, 4u << 20);
  EXPECT_TRUE(IsReadableHdf5(intact));

  for (double fraction : {0.5, 0.9}) {
    const std::string cut = PathFor("cut.h5");
    CopyPrefix(intact, cut, std::uintmax_t(fraction * double(size)));
    EXPECT_FALSE(IsReadableHdf5(cut)) << "truncated to " << fraction;
  }
  const std::string lastByte = PathFor("last_byte.h5");
  CopyPrefix(intact, lastByte, size - 1);
  EXPECT_FALSE(IsReadableHdf5(lastByte));

  EXPECT_TRUE(IsReadableHdf5(intact));  // checking does not change the file
}

// The bug (found by tests/mutation_test.py): a run file with a few flipped bytes crashed HDF5
// 1.10.8 itself (SIGSEGV in H5HG_read) inside the whole-file check, and so the campaign that
// scanned it. The check now reads in a child process, whose death means "damaged". Where HDF5
// does not crash on this file, it is found damaged all the same.
TEST_F(H5FileTest, AFileOnWhichHdf5CrashesIsDamagedNotACrash) {
  const std::string path = std::string(STICKSLIP_SOURCE_DIR) + "/tests/data/run_file_that_crashes_hdf5.h5";
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(IsReadableHdf5(path));
  EXPECT_FALSE(IsReadableHdf5(path, [](const Group&) {}));
  // And the checker goes on with the next file, in a new child.
  const std::string good = PathFor("good.h5");
  File::Create(good).Close();
  EXPECT_TRUE(IsReadableHdf5(good));
}

// Found by tests/mutation_test.py: flipped bytes gave a dataset's float type 15424 bits of
// precision, and HDF5 read that 30 KB run file for 27 s (h5dump alike), so a campaign over it
// took a minute to start. A check that has not answered in time finds the file damaged.
TEST_F(H5FileTest, AFileThatKeepsHdf5BusyIsDamagedOnceTheCheckRunsOutOfTime) {
  const std::string busy = std::string(STICKSLIP_SOURCE_DIR) + "/tests/data/run_file_that_keeps_hdf5_busy.h5";
  ASSERT_TRUE(fs::exists(busy));
  EXPECT_FALSE(detail::CheckerReadsWholeFile(busy, 1.0));
  // The checker goes on with the next file, in a new child.
  const std::string good = PathFor("good.h5");
  File::Create(good).Close();
  EXPECT_TRUE(detail::CheckerReadsWholeFile(good, 1.0));
}

TEST_F(H5FileTest, IsReadableHdf5FindsDamagedGroupsThatStillOpen) {
  // Opening checks little beyond the superblock and the file size; a damaged group index is
  // only found by walking the file. Each group's index is a B-tree ("TREE"), a local heap
  // ("HEAP") and symbol-table nodes ("SNOD"); break one signature at a time.
  const std::string intact = PathFor("intact.h5");
  {
    File file = File::Create(intact);
    Group runs = file.Root().CreateGroup("runs");
    for (int run = 0; run < 3; ++run) {
      Group group = runs.CreateGroup("run" + std::to_string(run));
      group.WriteDataset("x", std::vector<double>(1000, run), "d");
      group.CreateGroup("analysis").SetAttr("sticks", run);
    }
    file.Close();
  }
  ASSERT_TRUE(IsReadableHdf5(intact));
  const std::string bytes = ReadText(intact);

  int damaged = 0;
  int openedAnyway = 0;
  for (const std::string signature : {"TREE", "HEAP", "SNOD"}) {
    for (std::size_t at = bytes.find(signature); at != std::string::npos; at = bytes.find(signature, at + 1)) {
      const std::string path = PathFor("damaged.h5");
      std::ofstream(path, std::ios::binary) << std::string(bytes).replace(at, 4, "XXXX");
      ++damaged;
      try {
        File::OpenReadOnly(path).Root();
        ++openedAnyway;
      } catch (const std::runtime_error&) {
      }
      EXPECT_FALSE(IsReadableHdf5(path)) << signature << " at byte " << at;
    }
  }
  EXPECT_GE(damaged, 9);  // three of each at least: root, runs, a run
  EXPECT_GT(openedAnyway, 0) << "no damage got past opening, so this test proves nothing";
}

TEST_F(H5FileTest, LibraryVersionLooksLikeOne) {
  EXPECT_TRUE(std::regex_match(ss::h5::LibraryVersion(), std::regex(R"(\d+\.\d+\.\d+)"))) << ss::h5::LibraryVersion();
}

// Writes the file that the h5py and h5dump tests read.
void WriteFileForOtherReaders(const std::string& path) {
  File file = File::Create(path);
  Group root = file.Root();
  root.SetAttr("software", "stickslip");
  root.SetAttr("greek", std::string("\u00b5_d \u2713"));
  root.SetAttr("count", 42);
  root.SetAttr("dt", 0.001);
  Group run = root.CreateGroup("run");
  run.WriteDataset("x", std::vector<double>{1.5, 2.5, 3.5}, "d");
  run.WriteDataset("m", std::vector<std::int32_t>{1, 2, 3, 4, 5, 6}, "1", {2, 3});
  run.WriteDataset("empty", std::vector<double>{}, "rad");
  file.Close();
}

TEST_F(H5FileTest, H5pyReadsStringsAsStrAndDatasetsWithUnits) {
  // Debian's python3-h5py is installed for /usr/bin/python3; another python3 may come first
  // on PATH, so name it. Not skipped: the archive must be readable by h5py.
  ASSERT_EQ(RunShell("/usr/bin/python3 -c 'import h5py' 2>/dev/null"), 0)
      << "/usr/bin/python3 cannot import h5py: install python3-h5py";

  const std::string path = PathFor("for_h5py.h5");
  WriteFileForOtherReaders(path);
  const std::string script = PathFor("check.py");
  std::ofstream(script) << R"(import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], 'r')
s = f.attrs['software']
assert type(s) is str, repr(s)
assert s == 'stickslip', repr(s)
assert f.attrs['greek'] == '\u00b5_d \u2713', repr(f.attrs['greek'])
assert f.attrs['count'] == 42 and f.attrs['count'].dtype == np.int64, repr(f.attrs['count'])
assert f.attrs['dt'] == 0.001, repr(f.attrs['dt'])
x = f['run/x']
assert x.dtype == np.float64 and x[()].tolist() == [1.5, 2.5, 3.5], repr(x[()])
assert type(x.attrs['unit']) is str and x.attrs['unit'] == 'd', repr(x.attrs['unit'])
m = f['run/m']
assert m.dtype == np.int32 and m.shape == (2, 3) and m[1, 2] == 6, repr(m[()])
e = f['run/empty']
assert e.shape == (0,) and e[()].size == 0 and e.attrs['unit'] == 'rad', repr(e)
print('h5py ok')
)";
  const std::string output = PathFor("python.txt");
  EXPECT_EQ(RunShell("/usr/bin/python3 " + script + " " + path + " > " + output + " 2>&1"), 0) << ReadText(output);
  EXPECT_EQ(ReadText(output), "h5py ok\n");
}

TEST_F(H5FileTest, H5dumpReadsTheHeader) {
  const std::string path = PathFor("for_h5dump.h5");
  WriteFileForOtherReaders(path);
  const std::string output = PathFor("h5dump.txt");
  ASSERT_EQ(RunShell("h5dump -H " + path + " > " + output + " 2>&1"), 0) << "h5dump (hdf5-tools) failed:\n"
                                                                         << ReadText(output);
  const std::string header = ReadText(output);
  EXPECT_NE(header.find("DATASET \"x\""), std::string::npos) << header;
  EXPECT_NE(header.find("ATTRIBUTE \"unit\""), std::string::npos) << header;
  EXPECT_NE(header.find("H5T_CSET_UTF8"), std::string::npos) << header;
}

}  // namespace
