#include "campaign/format/build_info.h"

#include "git_commit.h"

namespace ss {

std::string SoftwareVersion() { return STICKSLIP_VERSION; }
std::string GitCommit() { return STICKSLIP_GIT_COMMIT; }
std::string Box2dVersion() { return STICKSLIP_BOX2D_VERSION; }

std::string WithThisBuild(const std::string& builds) {
  const std::string last = builds.substr(builds.find_last_of(' ') + 1);
  if (last == GitCommit()) return builds;
  return builds.empty() ? GitCommit() : builds + " " + GitCommit();
}

}  // namespace ss
