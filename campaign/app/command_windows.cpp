// stickslip windows FILE.h5... [--window R] [--from S] [analysis options] [--csv]: each run's statistics window by window of
// drive revolutions, and how full the intruder's track is there (from its snapshots), to see
// whether and when a steady state sets in. Reads run files, archives, and a running job's
// checkpoint or a kept state (campaign --keep-states), which hold the series so far.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/track_occupancy.h"
#include "analysis/window_statistics.h"
#include "campaign/app/commands.h"
#include "campaign/exec/reanalysis.h"
#include "campaign/format/checkpoint_file.h"
#include "campaign/format/format_version.h"
#include "campaign/format/run_file.h"
#include "campaign/h5/h5file.h"
#include "campaign/spec/job_json.h"
#include "core/units.h"

namespace ss {

namespace {

// A run's series and snapshots, with the name it is listed under and its intruder's orbit.
struct RunSeries {
  std::string name;
  double orbit;  // d: the track is the annulus of the intruder's radius about it
  Series series;
  Snapshots snapshots;
};

// Each run is named by its file's name and its job id.
std::vector<RunSeries> ReadRuns(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  std::vector<RunSeries> runs;
  h5::File file = h5::File::OpenReadOnly(path);
  const h5::Group root = file.Root();
  if (!IsCheckpoint(root)) {
    RequireKnownFormat(root, path);
    const h5::Group all = root.OpenGroup("runs");
    for (const std::string& id : all.Children()) {
      const h5::Group run = all.OpenGroup(id);
      if (!run.Has("series")) continue;  // a slim copy's run: nothing to window
      const JobDef job = JobFromJsonText(run.GetAttrString("job_json"));
      runs.push_back({name + ":" + id, job.cell.intruder_orbit_radius, ReadSeriesGroup(run),
                      run.Has("snapshots") ? ReadSnapshotsGroup(run) : Snapshots{}});
    }
    return runs;
  }
  file.Close();
  // A checkpoint or kept state: the series and snapshots so far, of the job it names.
  const JobDef job = ReadCheckpointJob(path);
  std::string problem;
  auto state = ReadCheckpoint(path, job, &problem);
  if (!state) throw std::runtime_error(path + ": " + problem);
  runs.push_back({name + ":" + JobId(job) + " to step " + std::to_string(state->world.step),
                  job.cell.intruder_orbit_radius, std::move(state->series), std::move(state->snapshots)});
  return runs;
}

// The mean track fraction over the snapshots taken in [begin, end) drive revolutions; dt is the
// run's time step.
double TrackFraction(const Snapshots& s, double dt, double begin, double end, double orbit) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < s.step.size(); ++k) {
    const double revolution = kDriveOmega * dt * static_cast<double>(s.step[k]) / (2.0 * kPi);
    if (revolution < begin || revolution >= end) continue;
    sum += AnnulusAreaFraction(s.xy[k], s.radius, orbit, 0.5 * kIntruderDiameter);
    ++n;
  }
  return n ? sum / n : std::nan("");
}

}  // namespace

int WindowsCommand(const std::vector<std::string>& paths, double window, double first_revolution,
                   const AnalysisChanges& changes, bool csv) {
  const char* row =
      csv ? "%s,%.3f,%.3f,%zu,%d,%.4f,%.4f,%.4f,%.4f,%.6f,%.3f,%.2f,%.3e,%.4f\n"
          : "| %s | %.3f | %.3f | %zu | %d | %.4f | %.4f | %.4f | %.4f | %.6f | %.3f | %.2f | %.3e | %.4f |\n";
  std::printf(
      csv ? "run,revolution_begin,revolution_end,samples,sticks,stuck_fraction,slack_stuck_fraction,"
            "below_threshold_fraction,near_drive_fraction,velocity_mode,velocity_mode_over_drive,mean_force,"
            "creep_velocity,track_fraction\n"
          : "| run | from rev | to rev | samples | sticks | stuck fraction | of it slack | below threshold | "
            "near drive | velocity mode (rad/tu) | mode / drive | mean F (m g) | creep (rad/tu) | track fraction |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& path : paths) {
    const AnalysisDef def = ReanalysisSettings(path, changes);
    for (const RunSeries& run : ReadRuns(path)) {
      const Series& s = run.series;
      if (s.size() < 2) continue;
      const double dt = (s.time.back() - s.time.front()) / static_cast<double>(s.step.back() - s.step.front());
      for (const WindowStatistics& w : StatisticsByWindow(s.time, s.theta_drive, s.theta_intruder, s.omega_intruder,
                                                          s.spring_force, kDriveOmega, def, window, first_revolution)) {
        const double track = TrackFraction(run.snapshots, dt, w.revolution_begin, w.revolution_end, run.orbit);
        std::printf(row, run.name.c_str(), w.revolution_begin, w.revolution_end, w.samples, w.n_sticks,
                    w.stuck_fraction, w.slack_stuck_fraction, w.below_threshold_fraction, w.near_drive_fraction,
                    w.velocity_mode, w.velocity_mode / kDriveOmega, w.mean_force, w.creep_velocity, track);
      }
    }
  }
  return 0;
}

}  // namespace ss
