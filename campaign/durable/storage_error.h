// A file the campaign could not write: a full disk, a quota, a read-only or vanished folder.
//
// It is not the job's failure, so the job is never stored as failed for it: the command stops
// with kStorageFaultExitCode, every stored run intact (each is a whole file or absent), and the
// same command resumes once the cause is gone. A writer removes its own temporary file before
// it throws, so a full disk is not left fuller and no stray file is left behind.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace ss {

constexpr int kStorageFaultExitCode = 4;

class StorageError : public std::runtime_error {
 public:
  // what(): "cannot write PATH: REASON".
  StorageError(const std::string& path, const std::string& reason);
};

// Why writing in `folder` failed, from the failure's text: "no space left on device" when it
// says so, or the file system has no block left for us (HDF5 may report the full disk only as
// "file write failed"); else `what` itself.
std::string StorageProblem(const std::string& folder, const std::string& what);

// Runs `write`, which writes `temporary` (and may rename it to `path`). On any failure removes
// `temporary` and throws StorageError naming `path`.
void WriteOrRemove(const std::string& path, const std::string& temporary, const std::function<void()>& write);

// Throws StorageError unless this process may create files in `folder`: refused before any
// work, rather than when the first run is stored.
void RequireWritableFolder(const std::string& folder);

}  // namespace ss
