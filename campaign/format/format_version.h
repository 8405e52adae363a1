// The archive format a file follows: its root attribute format_version, one of the versions
// campaign/format/layout.json describes. Every reader of a run file or an archive checks it, so a
// file of a format this build does not know is refused by name rather than misread.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "campaign/h5/h5file.h"

namespace ss {

// The version this build writes, and those it reads.
constexpr int kArchiveFormatVersion = 1;
std::vector<int> ReadableFormatVersions();

class UnknownFormat : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws UnknownFormat naming `path`, the version found (or that there is none) and the versions
// this build reads, unless root's format_version is one of them.
void RequireKnownFormat(const h5::Group& root, const std::string& path);

// The file opened read-only (waiting up to wait_seconds for a writer), its format checked.
h5::File OpenFormatFile(const std::string& path, double wait_seconds = 0);

}  // namespace ss
