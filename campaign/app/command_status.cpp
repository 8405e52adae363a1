// stickslip status ARCHIVE.h5: where a campaign stands, from the archive; and, when its run
// folder is beside it, whether a campaign is running on it and how far each unfinished job with
// a checkpoint has got. Safe while a campaign runs: it only reads, and waits out the master's
// brief writes (HDF5's file lock).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "campaign/app/commands.h"
#include "campaign/app/log.h"
#include "campaign/app/progress_line.h"
#include "campaign/durable/atomic_file.h"
#include "campaign/durable/campaign_lock.h"
#include "campaign/format/checkpoint_file.h"
#include "campaign/format/format_version.h"
#include "campaign/h5/h5file.h"
#include "campaign/spec/parameter_point.h"
#include "campaign/spec/run_outcome.h"
#include "campaign/store/run_store.h"

namespace ss {

namespace {

// The master holds the archive for writing while it copies one run in: well under a second.
constexpr double kWaitForTheMasterSeconds = 30.0;

// The per-point table: /campaign/table, one row per point with a stored run. A running
// campaign rewrites it at most every 10 minutes (Archive's table interval) and at its end, so
// it may count fewer runs than are stored: said, lest a point look short of its seeds.
void PrintTable(const h5::Group& table, std::size_t stored) {
  const auto column = [&](const char* name) { return table.ReadDoubles(name); };
  const auto phi = column("phi"), mu_d = column("mu_d_pb"), mu_s = column("mu_s_pb"),
             vi = column("velocity_iterations");
  const auto dt = column("dt"), seeds = column("n_seeds"), done = column("n_done"), bad_u = column("n_unstable");
  const auto bad_f = column("n_failed"), force = column("mean_force"), force_se = column("mean_force_se");
  const auto stuck = column("stuck_fraction"), sticks = column("total_sticks"), wait = column("waiting_time");
  double counted = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) counted += done[i] + bad_u[i] + bad_f[i];
  if (counted < static_cast<double>(stored))
    std::printf(
        "(the table counts %.0f of the %zu stored runs: a running campaign rewrites it every 10 minutes, "
        "and at its end)\n",
        counted, stored);
  // Whatever else sets points apart (a save interval, the intruder's spin) ends the row.
  const std::vector<std::string> method =
      PointDifferences(table.ReadStrings("point_json"), {"phi", "mu_d_pb", "mu_s_pb", "dt", "velocity_iterations"});
  const bool labelled = std::any_of(method.begin(), method.end(), [](const std::string& m) { return !m.empty(); });
  std::printf("%7s %7s %7s %7s %5s %9s %10s %9s %8s %7s %9s%s\n", "phi", "mu_d_pb", "mu_s_pb", "dt", "iter", "runs",
              "force", "+-", "stuck", "sticks", "waiting", labelled ? "  also" : "");
  for (std::size_t i = 0; i < phi.size(); ++i) {
    char runs[32];
    std::snprintf(runs, sizeof runs, "%.0f/%.0f%s", done[i], seeds[i], bad_u[i] + bad_f[i] > 0 ? "!" : "");
    std::printf("%7.4f %7.3f %7.3f %7.4f %5.0f %9s %10.3f %9.3f %8.3f %7.0f %9.2f%s%s\n", phi[i], mu_d[i], mu_s[i],
                dt[i], vi[i], runs, force[i], force_se[i], stuck[i], sticks[i], wait[i], method[i].empty() ? "" : "  ",
                method[i].c_str());
  }
}

// Whether a campaign is running, and one line per unfinished job with a checkpoint.
void PrintInProgress(const std::string& archive_path) {
  const RunStore store(archive_path + ".runs");
  if (!FileExists(store.directory())) return;  // an archive copied away from its run folder
  const bool running = CampaignLockHeld(archive_path + ".lock");
  const std::vector<std::string> ids = store.CheckpointedJobs();
  std::printf("%s; unfinished jobs with a checkpoint: %zu%s\n",
              running ? "running (a campaign holds its lock)" : "not running", ids.size(),
              !running && !ids.empty() ? " (a resumed campaign goes on from them)" : "");
  for (const std::string& id : ids) {
    std::optional<CheckpointProgress> p = ReadCheckpointProgress(store.CheckpointPathOf(id));
    if (!p) p = ReadCheckpointProgress(store.CheckpointPathOf(id) + ".prev");
    if (!p) {
      std::printf("  %s  checkpoint unreadable (the job starts over or from the one before)\n", id.c_str());
      continue;
    }
    std::printf("  %s  step %lld of %lld  %5.1f%%  saved %s ago\n", id.c_str(), static_cast<long long>(p->step),
                static_cast<long long>(p->steps), p->steps > 0 ? 100.0 * p->step / p->steps : 0.0,
                FormatDuration(p->age_seconds).c_str());
  }
}

}  // namespace

int StatusCommand(const std::string& path) {
  h5::File file = h5::File::OpenReadOnly(path, kWaitForTheMasterSeconds);
  // HDF5 itself can stall or crash on a damaged file, so the checker process reads it whole
  // first; the file held open here keeps the master from writing meanwhile.
  if (!h5::IsReadableHdf5(path)) {
    Log("stickslip status: " + path +
        " is damaged (HDF5 cannot read it whole); the next `stickslip campaign` "
        "on it rebuilds it from its run folder");
    return 1;
  }
  h5::Group root = file.Root();
  RequireKnownFormat(root, path);
  std::map<RunStatus, int> counts;
  std::size_t stored = 0;
  if (root.Has("runs")) {
    h5::Group runs = root.OpenGroup("runs");
    for (const std::string& id : runs.Children()) {
      const std::string status = runs.OpenGroup(id).GetAttrString("status");
      ++counts[ParseRunStatus(status).value_or(RunStatus::kFailed)];  // an unknown status is no success
      ++stored;
    }
  }
  long long jobs = static_cast<long long>(stored);
  if (root.Has("campaign")) {
    h5::Group campaign = root.OpenGroup("campaign");
    jobs = campaign.GetAttrInt("n_jobs");
    std::printf("campaign %s (sweep %s)\n", campaign.GetAttrString("name").c_str(),
                campaign.GetAttrString("sweep_hash").c_str());
  }
  std::printf("jobs %lld: done %d  failed %d  unstable %d  pending %lld\n", jobs, counts[RunStatus::kDone],
              counts[RunStatus::kFailed], counts[RunStatus::kUnstable], jobs - static_cast<long long>(stored));
  if (root.Has("campaign/table")) PrintTable(root.OpenGroup("campaign/table"), stored);
  file.Close();
  PrintInProgress(path);
  return 0;
}

}  // namespace ss
