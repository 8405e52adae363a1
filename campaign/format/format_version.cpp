#include "campaign/format/format_version.h"

namespace ss {

std::vector<int> ReadableFormatVersions() { return {kArchiveFormatVersion}; }

void RequireKnownFormat(const h5::Group& root, const std::string& path) {
  std::string understood;
  for (const int v : ReadableFormatVersions()) understood += (understood.empty() ? "" : ", ") + std::to_string(v);
  const std::string advice = "; this stickslip reads format_version " + understood +
                             " (campaign/format/layout.json): read it with the stickslip that wrote it";
  if (!root.HasAttr("format_version")) throw UnknownFormat(path + " has no format_version" + advice);
  std::string found;
  try {
    const std::int64_t version = root.GetAttrInt("format_version");
    for (const int v : ReadableFormatVersions())
      if (version == v) return;
    found = std::to_string(version);
  } catch (const std::runtime_error&) {
    found = "that is no integer";
  }
  throw UnknownFormat(path + " has format_version " + found + advice);
}

h5::File OpenFormatFile(const std::string& path, double wait_seconds) {
  h5::File file = h5::File::OpenReadOnly(path, wait_seconds);
  RequireKnownFormat(file.Root(), path);
  return file;
}

}  // namespace ss
