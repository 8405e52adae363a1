// stickslip slim ARCHIVE.h5 -o SLIM.h5: the archive without its time series and snapshots, for
// committing beside a study's results (format/slim_copy.h).
// stickslip slim --all-done FILE.h5 [--jobs LIST]: writes nothing; exit 0 when the file holds
// every job its campaign planned (or every job id LIST names, one a line, - for stdin) done,
// else 1 (2 when LIST cannot be read or names none): whether a slim copy needs refreshing.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "campaign/app/commands.h"
#include "campaign/app/log.h"
#include "campaign/durable/storage_error.h"
#include "campaign/format/slim_copy.h"

namespace ss {

namespace {

std::vector<std::string> ReadJobIds(std::istream& in) {
  std::vector<std::string> ids;
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    ids.push_back(line.substr(first, line.find_last_not_of(" \t\r") - first + 1));
  }
  return ids;
}

int AllDone(const SlimOptions& options) {
  std::vector<std::string> ids;
  if (!options.jobs_path.empty()) {
    std::ifstream file;
    if (options.jobs_path != "-") {
      file.open(options.jobs_path);
      if (!file) {
        Log("stickslip slim: cannot read " + options.jobs_path);
        return 2;
      }
    }
    ids = ReadJobIds(options.jobs_path == "-" ? std::cin : file);
    if (ids.empty()) {
      Log("stickslip slim: " + options.jobs_path + " lists no job id");
      return 2;
    }
  }
  try {
    return HoldsEveryJobDone(options.archive_path, ids) ? 0 : 1;
  } catch (const std::exception& e) {
    Log(std::string("stickslip slim: ") + e.what());
    return 1;
  }
}

}  // namespace

int SlimCommand(const SlimOptions& options) {
  if (options.all_done) return AllDone(options);
  if (options.output_path.empty()) {
    Log("stickslip slim: -o SLIM.h5 is required");
    return 2;
  }
  std::error_code error;
  if (std::filesystem::absolute(options.archive_path, error) == std::filesystem::absolute(options.output_path, error)) {
    Log("stickslip slim: the output would replace the archive itself");
    return 2;
  }
  try {
    WriteSlimCopy(options.archive_path, options.output_path);
  } catch (const StorageError& e) {
    Log(std::string("stickslip slim: ") + e.what());
    return kStorageFaultExitCode;
  } catch (const std::exception& e) {
    Log(std::string("stickslip slim: ") + e.what());
    return 2;
  }
  std::printf("%s\n", options.output_path.c_str());
  return 0;
}

}  // namespace ss
