// stickslip analyze FILE.h5: recompute every stored run's analysis, without rerunning anything.
#include <cstdio>

#include "campaign/app/commands.h"
#include "campaign/app/log.h"
#include "campaign/store/run_file.h"

namespace ss {

int AnalyzeCommand(const std::string& path, const AnalysisDef& def) {
  ValidateAnalysisDef(def);
  h5::File file = h5::File::OpenReadWrite(path);
  h5::Group root = file.Root();
  if (!root.Has("runs")) {
    Log("stickslip analyze: " + path + " holds no runs");
    return 1;
  }
  h5::Group runs = root.OpenGroup("runs");
  std::printf("%-16s %6s %6s %8s %10s %9s %11s %12s\n", "job_id", "phi", "mu_d", "n_sticks",
              "mean_force", "stuck", "creep", "waiting");
  for (const std::string& id : runs.Children()) {
    h5::Group run = runs.OpenGroup(id);
    const RunStatistics s = AnalyzeStoredRun(run, def);
    std::printf("%-16s %6.4f %6.3f %8d %10.3f %9.3f %11.3e %12.2f\n", id.c_str(),
                run.GetAttrDouble("phi"), run.GetAttrDouble("mu_d_pb"), s.n_sticks, s.mean_force,
                s.stuck_fraction, s.creep_velocity, s.waiting_time);
  }
  file.Close();
  return 0;
}

}  // namespace ss
