// Sweep files: a campaign's parameter points, expanded into the list of jobs it runs.
// The format is documented in sweeps/README.md.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "analysis/analysis_settings.h"
#include "core/job.h"

namespace ss {

// Every problem found in one go, each line naming where it is ("grids[1] {phi: 0.9}: ...").
class SweepError : public std::runtime_error {
 public:
  explicit SweepError(const std::vector<std::string>& problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

struct SweepDef {
  std::string name;
  // Grid by grid, combination by combination (first key in sorted order slowest), seed fastest.
  std::vector<JobDef> jobs;
  AnalysisDef analysis;        // campaign-wide; AnalysisDef's defaults where the file says nothing
  std::string canonical_text;  // the sweep's JSON dumped canonically (sorted keys, no whitespace)
  std::string hash;            // Fnv1a64Hex(canonical_text)
};

// The keys a sweep file may hold at its top level.
const std::vector<std::string>& SweepKeys();

// Parses (json_text.h's limits) and validates the whole sweep and every job in it before
// anything runs; throws JsonTextError, or SweepError listing every problem found.
SweepDef ParseSweepText(const std::string& text);
SweepDef ReadSweepFile(const std::string& path);

// The sweep of `sweep_text` (a stored canonical text) with its analysis block set to `def`,
// velocity_frame_interval left out at 0 as sweeps written before it had it.
SweepDef SweepWithAnalysis(const std::string& sweep_text, const AnalysisDef& def);
// How the sweep `after` differs from `before` (canonical texts both), one line per JSON Patch
// operation: "  replace /grids/0/phi/1: 0.7 -> 0.8\n".
std::string SweepDifferences(const std::string& before, const std::string& after);

// Relative cost of a job, for scheduling the longest first and for dry runs:
// steps * grains * (1 + velocity_iterations / 10). See sweep.cpp for the measurements.
double EstimatedCost(const JobDef& job);
// Rough single-core wall time of a job, calibrated on this project's reference runs.
double EstimatedSeconds(const JobDef& job);
// The measured time of the jobs that have one (a campaign's done runs, by job id) over their
// EstimatedSeconds: how much slower (above 1) this machine runs them; 0 when none is measured.
double MeasuredOverEstimated(const std::vector<JobDef>& jobs, const std::map<std::string, double>& measured_seconds);

}  // namespace ss
