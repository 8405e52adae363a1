// One campaign per archive at a time: an flock on ARCHIVE.lock, held for the whole campaign.
// The kernel drops it when the process dies, even by SIGKILL, so a crash never leaves it stuck.
#pragma once

#include <string>

namespace ss {

class CampaignLock {
 public:
  // Throws std::runtime_error when another process holds the lock.
  explicit CampaignLock(const std::string& path);
  ~CampaignLock();
  CampaignLock(const CampaignLock&) = delete;
  CampaignLock& operator=(const CampaignLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace ss
