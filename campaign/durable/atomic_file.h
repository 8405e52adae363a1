// Writing a file so it is either whole or absent: write a temporary beside it, fsync, rename.
#pragma once

#include <string>
#include <vector>

namespace ss {

bool FileExists(const std::string& path);
std::string DirectoryOf(const std::string& path);  // "." for a bare file name
std::string TemporaryPathFor(const std::string& path);
// The names of a folder's entries, "." and ".." included; none when it cannot be read.
std::vector<std::string> NamesIn(const std::string& folder);
// Removes the temporaries of `path` left by killed processes (call under the campaign's lock).
void RemoveTemporariesOf(const std::string& path);
// fsyncs `temporary`, renames it over `path`, and fsyncs the directory so the rename survives.
void CommitFile(const std::string& temporary, const std::string& path);

}  // namespace ss
