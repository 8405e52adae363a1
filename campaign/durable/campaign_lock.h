// One campaign per archive at a time: an flock on ARCHIVE.lock, held for the whole campaign.
// The kernel drops it when the process dies, even by SIGKILL, so a crash never leaves it stuck.
// `stickslip status` asks whether it is held by trying for a shared lock for an instant, so a
// campaign starting at that instant tries again for a second before it refuses.
#pragma once

#include <string>

namespace ss {

class CampaignLock {
 public:
  // Throws std::runtime_error when another process holds the lock, or when the file system
  // cannot lock and HDF5_USE_FILE_LOCKING is not FALSE (then it goes on unlocked; warning()).
  explicit CampaignLock(const std::string& path);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;
  // Why the campaign runs without the lock; empty when it holds it.
  const std::string& warning() const { return warning_; }

 private:
  int fd_ = -1;
  std::string warning_;
};

// Whether a campaign holds the lock at `path` now (false when there is no lock file).
bool CampaignLockHeld(const std::string& path);

}  // namespace ss
