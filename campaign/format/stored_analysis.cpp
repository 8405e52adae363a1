#include "campaign/format/stored_analysis.h"

#include <vector>

#include "campaign/format/run_file.h"
#include "campaign/spec/job_json.h"
#include "core/units.h"

namespace ss {

double StuckForceRate(const JobDef& job) { return kSpringConstant * kDriveOmega / job.cell.intruder_orbit_radius; }

RunStatistics AnalyzeSeries(const h5::Group& run, const AnalysisDef& def) {
  h5::Group series = run.OpenGroup("series");
  const std::vector<double> time = series.ReadDoubles("time"), force = series.ReadDoubles("spring_force"),
                            theta = series.ReadDoubles("theta_intruder"), omega = series.ReadDoubles("omega_intruder");
  RunStatistics st = AnalyzeRun(time, series.ReadDoubles("theta_drive"), theta, omega, force, def);
  // The run's own cell and save points: what its job says, as it was run.
  const JobDef job = JobFromJsonText(run.GetAttrString("job_json"));
  st.stick_rises = StickRises(time, force, st.sticks, StuckForceRate(job));
  st.slip_ringdowns = SlipRingdowns(time, series.ReadDoubles("kinetic_energy"), omega, kDriveOmega, st.sticks);
  st.releases = ReleasesFromSavePoints(series.ReadInt64s("step"), time, theta, force, job.method.save_interval);
  return st;
}

RunStatistics AnalyzeStoredRun(h5::Group& run, const AnalysisDef& def) {
  const RunStatistics stats = AnalyzeSeries(run, def);
  WriteAnalysis(run, stats, def);
  WriteContentDigest(run);
  return stats;
}

RunStatistics StatisticsForTable(const h5::Group& run, const AnalysisDef& def) {
  return run.Has("series") ? AnalyzeSeries(run, def) : ReadAnalysis(run);
}

}  // namespace ss
