// Jobs as JSON: the job file a user writes, and the canonical form whose hash is the job's id.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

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

// Parses (json_text.h's limits) and validates; resolves grain counts from phi and revolutions to
// steps. Throws JsonTextError, or JobError listing every unknown key, wrong type and out-of-range
// value.
JobDef JobFromJsonText(const std::string& text);
JobDef ReadJobFile(const std::string& path);

// Every field that changes a result, fully resolved, keys sorted, no whitespace: the job_json
// stored with each run, whose hash is the job's id.
std::string CanonicalJsonText(const JobDef& job);
// 16 hex digits: FNV-1a 64 of CanonicalJsonText(job).
std::string JobId(const JobDef& job);
std::string Fnv1a64Hex(const std::string& text);

// Whether two jobs' cells are the same: their rings and the intruder's orbit, as the canonical
// JSON states them.
bool SameCell(const JobDef& a, const JobDef& b);

// A top-level scalar of the canonical JSON (the cell, an object, is none): a store keeps each as
// an attribute of its own, so h5py users filter on them directly.
struct CanonicalScalar {
  enum class Kind { kFlag, kInteger, kNumber, kText };
  std::string key;
  Kind kind = Kind::kNumber;
  std::int64_t integer = 0;  // kFlag (0 or 1) and kInteger
  double number = 0.0;       // kNumber
  std::string text;          // kText
};
// In key order.
std::vector<CanonicalScalar> CanonicalScalars(const JobDef& job);

}  // namespace ss
