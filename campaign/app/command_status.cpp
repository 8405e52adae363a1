// stickslip status ARCHIVE.h5: where a campaign stands, from the archive alone.
#include <cmath>
#include <cstdio>
#include <map>

#include "campaign/app/commands.h"
#include "campaign/spec/run_outcome.h"
#include "campaign/store/h5file.h"

namespace ss {

int StatusCommand(const std::string& path) {
  h5::File file = h5::File::OpenReadOnly(path);
  h5::Group root = file.Root();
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
  if (!root.Has("campaign/table")) return 0;
  h5::Group table = root.OpenGroup("campaign/table");
  const auto column = [&](const char* name) { return table.ReadDoubles(name); };
  const auto phi = column("phi"), mu_d = column("mu_d_pb"), mu_s = column("mu_s_pb"), vi = column("velocity_iterations");
  const auto dt = column("dt"), seeds = column("n_seeds"), done = column("n_done"), bad_u = column("n_unstable");
  const auto bad_f = column("n_failed"), force = column("mean_force"), force_se = column("mean_force_se");
  const auto stuck = column("stuck_fraction"), sticks = column("total_sticks"), wait = column("waiting_time");
  std::printf("%7s %7s %7s %7s %5s %9s %10s %9s %8s %7s %9s\n", "phi", "mu_d_pb", "mu_s_pb", "dt", "iter",
              "runs", "force", "+-", "stuck", "sticks", "waiting");
  for (std::size_t i = 0; i < phi.size(); ++i) {
    char runs[32];
    std::snprintf(runs, sizeof runs, "%.0f/%.0f%s", done[i], seeds[i], bad_u[i] + bad_f[i] > 0 ? "!" : "");
    std::printf("%7.4f %7.3f %7.3f %7.4f %5.0f %9s %10.3f %9.3f %8.3f %7.0f %9.2f\n", phi[i], mu_d[i], mu_s[i],
                dt[i], vi[i], runs, force[i], force_se[i], stuck[i], sticks[i], wait[i]);
  }
  return 0;
}

}  // namespace ss
