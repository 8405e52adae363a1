// Jobs as JSON: the job file a user writes, and the canonical form whose hash is the job's id.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/job.h"

namespace ss {

// Every problem found in one go, each line naming its key.
class JobError : public std::runtime_error {
 public:
  explicit JobError(const std::vector<std::string>& problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// The keys a job may hold. Run length: exactly one of `steps` or `revolutions`.
const std::vector<std::string>& JobKeys();

// Parses and validates; resolves grain counts from phi and revolutions to steps.
// Throws JobError listing every unknown key, wrong type and out-of-range value.
JobDef JobFromJson(const nlohmann::json& j);
JobDef ReadJobFile(const std::string& path);

// Every field that changes a result, fully resolved, keys sorted.
nlohmann::json CanonicalJson(const JobDef& job);
// 16 hex digits: FNV-1a 64 of CanonicalJson(job).dump().
std::string JobId(const JobDef& job);
std::string Fnv1a64Hex(const std::string& text);

}  // namespace ss
