// The subcommands of the one executable, each in its own file.
#pragma once

#include <string>
#include <vector>

#include "campaign/spec/analysis_json.h"

namespace ss {

// from_path: a saved state of the same packing and dt (bench --make-state) the job goes on from.
int RunCommand(const std::string& job_path, const std::string& out_path, bool overwrite, const std::string& from_path);
// `changes`: the analysis keys given on the command line, with their values.
int AnalyzeCommand(const std::string& path, const std::string& out_path, const AnalysisChanges& changes);
// Each run's statistics window by window of `window` drive revolutions, as a table on stdout.
// The first window starts at `first_revolution`.
// `changes`: the analysis keys given on the command line (as AnalyzeCommand's); the rest are the
// file's own.
int WindowsCommand(const std::vector<std::string>& paths, double window, double first_revolution,
                   const AnalysisChanges& changes, bool csv);
struct BenchOptions {
  long long steps = 3000, chunk = 250;
  bool scaling = false, save_points = false;
  std::string state_path;           // start from this checkpoint's state (a loaded, jammed pack)
  std::string make_state_path;      // instead: run the reference job (or make_state_job) and save its state here
  std::string make_state_job;       // a job file: its state at its first save point at or after make_state_time
  double make_state_time = 1454.4;  // time units before the state is saved: one revolution
  std::string only;                 // with state_path: only this method (its name or bracketed label)
};
int BenchCommand(const BenchOptions& options);
struct CampaignOptions {
  std::string sweep_path, archive_path;
  std::vector<std::string> reuse;  // archives whose identical, done runs are taken, not rerun
  bool retry_failed = false, dry_run = false;
  double checkpoint_seconds = 600;
  double keep_states_every = 0.0;  // time units; 0 = keep no states
};
int CampaignCommand(const CampaignOptions& options);
int StatusCommand(const std::string& archive_path);
struct SlimOptions {
  std::string archive_path, output_path;
  bool all_done = false;  // write nothing: whether every planned job (or every one of jobs_path) is done
  std::string jobs_path;  // job ids one a line, "-" for stdin
};
int SlimCommand(const SlimOptions& options);
// Exit 0 when every file can be read whole (h5file.h, IsReadableHdf5), else 1.
int CheckCommand(const std::vector<std::string>& paths);

}  // namespace ss
