#include "campaign/durable/campaign_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

namespace ss {

CampaignLock::CampaignLock(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": " + std::strerror(errno));
  bool locked = false;
  int error = EWOULDBLOCK;
  for (int attempt = 0; attempt < 20 && !locked && error == EWOULDBLOCK; ++attempt) {
    locked = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
    if (locked) break;
    error = errno == EINTR ? EWOULDBLOCK : errno;
    if (error == EWOULDBLOCK) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!locked && error != EWOULDBLOCK) {
    // Not held but refused: a file system without locks (Lustre without -o flock: ENOSYS; NFS
    // without its lock service: ENOLCK), where HDF5's locking fails too. Saying "another
    // campaign" there sent users hunting one. Whoever told HDF5 not to lock may go on unlocked.
    const char* hdf5 = std::getenv("HDF5_USE_FILE_LOCKING");
    const std::string why = "cannot lock " + path + ": " + std::strerror(error);
    if (hdf5 && (std::string(hdf5) == "FALSE" || std::string(hdf5) == "0")) {
      warning_ = why + "; going on without the lock (HDF5_USE_FILE_LOCKING=" + hdf5 +
                 "): start no second campaign on this archive";
      return;
    }
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error(why +
                             "; this file system does not lock files (on Lustre mount it with -o flock, on "
                             "NFS run its lock service), or run with HDF5_USE_FILE_LOCKING=FALSE and never two "
                             "campaigns on one archive: README, \"Several hosts\"");
  }
  if (!locked) {
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("another campaign is running on this archive (lock " + path + " is held)");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0 && ::write(fd_, pid.data(), pid.size()) < 0) {
    // The pid is only a hint for people; the flock is what counts.
  }
}

CampaignLock::~CampaignLock() {
  if (fd_ >= 0) ::close(fd_);
}

bool CampaignLockHeld(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // and with it the shared lock, if it was taken
  return held;
}

}  // namespace ss
