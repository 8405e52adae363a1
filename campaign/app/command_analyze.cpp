// stickslip analyze FILE.h5 [-o OUT.h5]: recompute every stored run's analysis, without rerunning
// anything, under the file's settings (an archive's sweep's analysis block, else the defaults)
// with the options given changed. A run file of `stickslip run` is rewritten in place unless -o
// is given. A campaign's archive or run file never is: they follow the sweep's analysis
// settings, and the next session would add runs analysed the old way beside the new ones. Their
// re-analysis goes to a new file; an archive's with the sweep text and the point table to match,
// ready for the figures.
#include <cstdio>
#include <filesystem>

#include "campaign/app/commands.h"
#include "campaign/app/log.h"
#include "campaign/durable/atomic_file.h"
#include "campaign/durable/campaign_lock.h"
#include "campaign/durable/storage_error.h"
#include "campaign/exec/reanalysis.h"

namespace ss {

namespace {

void PrintStatistics(const std::map<std::string, RunStatistics>& stats) {
  std::printf("%-16s %8s %10s %9s %11s %12s\n", "job_id", "n_sticks", "mean_force", "stuck", "creep", "waiting");
  for (const auto& [id, s] : stats)
    std::printf("%-16s %8d %10.3f %9.3f %11.3e %12.2f\n", id.c_str(), s.n_sticks, s.mean_force, s.stuck_fraction,
                s.creep_velocity, s.waiting_time);
}

}  // namespace

int AnalyzeCommand(const std::string& path, const std::string& out_path, const AnalysisChanges& changes) {
  // First: the running master may hold the archive for writing, which the whole-file check of
  // KindOfStoredFile would take for damage.
  if (CampaignLockHeld(path + ".lock")) {
    Log("stickslip analyze: a campaign is running on " + path + "; analyse it once the session has ended");
    return 1;
  }
  const StoredFile kind = KindOfStoredFile(path);
  if (kind == StoredFile::kNoRuns) {
    Log("stickslip analyze: " + path + " holds no runs");
    return 1;
  }
  if (const auto slim = RunsWithoutSeries(path); !slim.empty()) {
    Log("stickslip analyze: " + path + ": " + std::to_string(slim.size()) +
        " run(s) have no series to analyse again"
        " (the first: " +
        slim.front() + "; taken from a slim copy, or a slim copy itself); nothing was written");
    return 1;
  }
  const bool in_campaign =
      kind == StoredFile::kArchive || std::filesystem::path(path).parent_path().extension() == ".runs";
  if (out_path.empty() && in_campaign) {
    Log("stickslip analyze: " + path +
        " belongs to a campaign and follows its sweep's analysis "
        "settings; write the re-analysis to a new file with -o OUT.h5");
    return 1;
  }
  const AnalysisDef def = ReanalysisSettings(path, changes);
  if (!out_path.empty() && FileExists(out_path)) {
    Log("stickslip analyze: " + out_path + " exists; name a new file");
    return 1;
  }
  // Into a copy, renamed into place once whole: a failure midway leaves the file as it was.
  const std::string target = out_path.empty() ? path : out_path;
  const std::string temporary = TemporaryPathFor(target);
  std::map<std::string, RunStatistics> stats;
  WriteOrRemove(target, temporary, [&] {
    std::filesystem::copy_file(path, temporary);
    stats = ReanalyzeFile(temporary, def);
    CommitFile(temporary, target);
  });
  PrintStatistics(stats);
  if (!out_path.empty()) Log("stickslip analyze: " + out_path + " written");
  return 0;
}

}  // namespace ss
