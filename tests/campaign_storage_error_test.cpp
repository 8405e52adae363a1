#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "campaign/durable/atomic_file.h"
#include "campaign/durable/storage_error.h"

namespace ss {
namespace {

TEST(StorageError, AFullDiskIsSaidSoWhateverTheWriterSaid) {
  // HDF5's sec2 driver says it with errno; our own writers with strerror.
  EXPECT_EQ(StorageProblem("/tmp", "file write failed: ..., errno = 28, error message = 'No space left on device'"),
            "no space left on device");
  EXPECT_EQ(StorageProblem("/tmp", "fsync failed: No space left on device"), "no space left on device");
  EXPECT_EQ(StorageProblem("/tmp", "write: Disk quota exceeded"), "no space left (disk quota exceeded)");
  EXPECT_EQ(StorageProblem("/tmp", "h5: cannot create group 'runs'"), "h5: cannot create group 'runs'");
}

TEST(StorageError, AFailedWriteRemovesItsTemporaryAndNamesThePath) {
  const std::string path = "/tmp/stickslip_storage_" + std::to_string(::getpid()) + ".h5";
  const std::string temporary = TemporaryPathFor(path);
  try {
    WriteOrRemove(path, temporary, [&] {
      std::ofstream(temporary) << "half a file";
      throw std::runtime_error("write failed: No space left on device");
    });
    FAIL() << "no StorageError";
  } catch (const StorageError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write " + path + ": no space left on device");
  }
  EXPECT_FALSE(FileExists(temporary));
  EXPECT_FALSE(FileExists(path));
}

TEST(StorageError, AFolderThatCannotBeWrittenIsRefused) {
  EXPECT_NO_THROW(RequireWritableFolder("/tmp"));
  EXPECT_THROW(RequireWritableFolder("/nonexistent/folder"), StorageError);
}

TEST(StorageError, LeftoverTemporariesOfAFileAreRemovedAndNothingElse) {
  const std::string path = "/tmp/stickslip_leftovers_" + std::to_string(::getpid()) + ".h5";
  for (const std::string& name : {path, path + ".tmp.1", path + ".tmp.99", path + ".lock"}) std::ofstream(name) << "x";
  RemoveTemporariesOf(path);
  EXPECT_TRUE(FileExists(path));
  EXPECT_TRUE(FileExists(path + ".lock"));
  EXPECT_FALSE(FileExists(path + ".tmp.1"));
  EXPECT_FALSE(FileExists(path + ".tmp.99"));
  std::remove(path.c_str());
  std::remove((path + ".lock").c_str());
}

}  // namespace
}  // namespace ss
