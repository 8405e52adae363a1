// What built this binary, as the archive's root attributes and `stickslip --version` name it.
#pragma once

#include <string>

namespace ss {

std::string SoftwareVersion();  // the project's version, CMakeLists.txt
std::string GitCommit();        // stamped at build time; "-modified" for uncommitted changes
// A run's builds, the commits that computed it, oldest first and space-separated (a campaign
// resumed after a rebuild goes on from a checkpoint with another binary): `builds` with this
// one added, unless it is already the last.
std::string WithThisBuild(const std::string& builds);
// The installed Box2D package's version, from CMake's find_package: Box2D 2.4.1's own
// b2_version still says 2.4.0.
std::string Box2dVersion();

}  // namespace ss
