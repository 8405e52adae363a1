#include "campaign/durable/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace ss {

namespace {

void FsyncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) throw std::runtime_error(path + ": " + std::strerror(errno));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw std::runtime_error(path + ": fsync failed: " + std::strerror(errno));
}

}  // namespace

std::string DirectoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
}

bool FileExists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

std::string TemporaryPathFor(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

std::vector<std::string> NamesIn(const std::string& folder) {
  std::vector<std::string> names;
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return names;
  while (const dirent* entry = ::readdir(dir)) names.emplace_back(entry->d_name);
  ::closedir(dir);
  return names;
}

void RemoveTemporariesOf(const std::string& path) {
  const std::string folder = DirectoryOf(path);
  const std::string prefix = path.substr(path.find_last_of('/') + 1) + ".tmp.";
  for (const std::string& name : NamesIn(folder))
    if (name.rfind(prefix, 0) == 0) std::remove((folder + "/" + name).c_str());
}

void CommitFile(const std::string& temporary, const std::string& path) {
  FsyncPath(temporary, O_RDONLY);
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    throw std::runtime_error("rename " + temporary + " -> " + path + ": " + std::strerror(errno));
  FsyncPath(DirectoryOf(path), O_RDONLY | O_DIRECTORY);
}

}  // namespace ss
