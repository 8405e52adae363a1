#include "campaign/store/build_info.h"

#include "git_commit.h"

namespace ss {

std::string SoftwareVersion() { return STICKSLIP_VERSION; }
std::string GitCommit() { return STICKSLIP_GIT_COMMIT; }
std::string Box2dVersion() { return STICKSLIP_BOX2D_VERSION; }

}  // namespace ss
