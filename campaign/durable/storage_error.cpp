#include "campaign/durable/storage_error.h"

#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "campaign/durable/atomic_file.h"

namespace ss {

StorageError::StorageError(const std::string& path, const std::string& reason)
    : std::runtime_error("cannot write " + path + ": " + reason) {}

std::string StorageProblem(const std::string& folder, const std::string& what) {
  const bool said =
      what.find(std::strerror(ENOSPC)) != std::string::npos || what.find("errno = 28,") != std::string::npos;
  if (what.find(std::strerror(EDQUOT)) != std::string::npos) return "no space left (disk quota exceeded)";
  struct statvfs fs {};
  const bool full = ::statvfs(folder.c_str(), &fs) == 0 && fs.f_bavail == 0;
  if (said || full) return "no space left on device";
  return what;
}

void WriteOrRemove(const std::string& path, const std::string& temporary, const std::function<void()>& write) {
  try {
    write();
  } catch (const std::exception& e) {
    std::remove(temporary.c_str());
    throw StorageError(path, StorageProblem(DirectoryOf(path), e.what()));
  }
}

void RequireWritableFolder(const std::string& folder) {
  if (::access(folder.c_str(), W_OK | X_OK) != 0) throw StorageError(folder, std::strerror(errno));
}

}  // namespace ss
