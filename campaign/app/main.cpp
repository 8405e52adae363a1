// stickslip: one executable, one subcommand per job a user has.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>

#include "campaign/app/commands.h"
#include "campaign/app/log.h"
#include "campaign/durable/storage_error.h"
#include "campaign/format/build_info.h"
#include "campaign/h5/h5file.h"
#include "campaign/spec/analysis_json.h"

// The analysis options given, as the keys of the sweep's analysis block (an option is named
// after its key): the rest keep the file's own settings.
ss::AnalysisChanges GivenAnalysisKeys(const CLI::App& analyze, const ss::AnalysisDef& values) {
  const std::vector<std::string>& all = ss::AnalysisKeys();
  ss::AnalysisChanges given{values, {}};
  for (const CLI::Option* option : analyze.get_options()) {
    if (!option->count() || option->get_lnames().empty()) continue;
    std::string key = option->get_lnames().back();
    std::replace(key.begin(), key.end(), '-', '_');
    if (std::find(all.begin(), all.end(), key) != all.end()) given.keys.push_back(key);
  }
  return given;
}

// The analysis settings as options, each named after its key in a sweep's analysis block.
void AddAnalysisOptions(CLI::App* app, ss::AnalysisDef& def) {
  app->add_option("--velocity-frame-interval", def.velocity_frame_interval,
                  "velocity from the intruder's angle at camera frames this many time units apart (0.55368: the "
                  "paper's 0.02 s); 0 = the recorded omega")
      ->capture_default_str();
  app->add_option("--omega-threshold", def.omega_threshold, "stick threshold, rad per time unit")
      ->capture_default_str();
  app->add_option("--min-stick-duration", def.min_stick_duration, "time units")->capture_default_str();
  app->add_option("--skip-revolutions", def.skip_revolutions, "transient excluded, drive revolutions")
      ->capture_default_str();
  app->add_option("--velocity-bins", def.velocity_bins)->capture_default_str();
  app->add_option("--velocity-min", def.velocity_min)->capture_default_str();
  app->add_option("--velocity-max", def.velocity_max)->capture_default_str();
  app->add_option("--force-bins", def.force_bins)->capture_default_str();
  app->add_option("--force-min", def.force_min)->capture_default_str();
  app->add_option("--force-max", def.force_max)->capture_default_str();
  app->add_option("--min-sticks,--min-sticks-for-statistics", def.min_sticks_for_statistics, "fewer sticks are flagged")
      ->capture_default_str();
}

// CLI11's PositiveNumber reports its range as 0 to DBL_MAX, all 309 digits of it.
const CLI::Validator kPositive(
    [](std::string& text) {
      double value = 0.0;
      if (CLI::detail::lexical_cast(text, value) && value > 0.0) return std::string();
      return "must be a positive number, not " + text;
    },
    "POSITIVE");

int main(int argc, char** argv) {
  CLI::App app{"stickslip: intruder stick-slip campaigns (Carlevaro et al., PRE 101, 012909)"};
  app.require_subcommand(1);
  // What a result names: the same versions as an archive's root attributes.
  app.set_version_flag("--version", "stickslip " + ss::SoftwareVersion() + " (git " + ss::GitCommit() + "), Box2D " +
                                        ss::Box2dVersion() + ", HDF5 " + ss::h5::LibraryVersion());

  std::string job_path, out_path;
  bool overwrite = false;
  CLI::App* run = app.add_subcommand("run", "Run one job file and write its result file");
  run->add_option("job", job_path, "job JSON file")->required();
  run->add_option("-o,--output", out_path, "result HDF5 file")->required();
  run->add_flag("--overwrite", overwrite, "replace an existing output file");
  std::string from_path;
  run->add_option("--from", from_path, "go on from this saved state of the same packing and dt (bench --make-state)")
      ->check(CLI::ExistingFile);

  std::string analyze_path, analyze_out;
  ss::AnalysisDef def;
  CLI::App* analyze = app.add_subcommand("analyze", "Recompute every run's analysis in a file");
  analyze->add_option("file", analyze_path, "run file or archive")->required()->check(CLI::ExistingFile);
  analyze->add_option("-o,--output", analyze_out, "write the re-analysed file here (required for an archive)");
  AddAnalysisOptions(analyze, def);

  ss::BenchOptions b;
  CLI::App* bench = app.add_subcommand("bench", "Time the product's loop against a bare Box2D loop");
  bench->add_option("--steps", b.steps, "steps per loop and setting (at dt 0.001; the same time at other dt)")
      ->capture_default_str()
      ->check(kPositive);
  bench->add_option("--chunk", b.chunk, "steps per alternation")->capture_default_str()->check(kPositive);
  bench->add_flag("--scaling", b.scaling, "the default method's ms per time unit against grain count and dt instead");
  bench->add_flag("--save-points", b.save_points, "the cost of save points and checkpoints (one per chunk) instead");
  bench->add_option("--state", b.state_path, "start every method from this checkpoint (see --make-state)")
      ->check(CLI::ExistingFile);
  bench->add_option("--make-state", b.make_state_path, "run the reference job, save its state to this file, and stop");
  bench->add_option("--only", b.only,
                    "with --state: only this method, by its name or its label in brackets, e.g. default");
  bench->add_option("--make-state-time", b.make_state_time, "time units before --make-state saves")
      ->capture_default_str()
      ->check(kPositive);
  bench
      ->add_option("--job", b.make_state_job,
                   "with --make-state: this job instead, saved at its first save point from --make-state-time on, "
                   "as its campaign run would have it")
      ->check(CLI::ExistingFile);

  std::vector<std::string> windows_paths;
  double window = 0.5, window_from = 0.0;
  ss::AnalysisDef window_def;
  bool windows_csv = false;
  CLI::App* windows =
      app.add_subcommand("windows",
                         "Each run's statistics window by window of drive revolutions: "
                         "the stuck fraction, velocity mode, creep and how full the intruder's track is");
  windows->add_option("files", windows_paths, "run files, archives, checkpoints or kept states")
      ->required()
      ->check(CLI::ExistingFile);
  windows->add_option("--window", window, "drive revolutions per window")->capture_default_str()->check(kPositive);
  windows
      ->add_option("--from", window_from, "drive revolution where the first window starts (earlier samples left out)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  AddAnalysisOptions(windows, window_def);  // as analyze's: the rest keep the file's own settings
  windows->add_flag("--csv", windows_csv, "comma-separated values instead of a Markdown table");

  ss::CampaignOptions c;
  CLI::App* campaign = app.add_subcommand("campaign", "Run a sweep, alone or under mpirun; resumes where it stopped");
  campaign->add_option("sweep", c.sweep_path, "sweep JSON file")->required();
  campaign->add_option("-o,--output", c.archive_path, "campaign archive (HDF5)")->required();
  campaign->add_flag("--retry-failed", c.retry_failed, "run failed and unstable jobs again");
  campaign->add_flag("--dry-run", c.dry_run, "list the jobs and their estimated cost; run nothing");
  campaign->add_option("--reuse", c.reuse,
                       "another campaign's archive: its done runs of the same jobs, analysed alike, are copied in "
                       "instead of run again (repeatable)");
  campaign
      ->add_option("--checkpoint-seconds", c.checkpoint_seconds,
                   "wall time between a running job's checkpoints (taken at save points)")
      ->capture_default_str()
      ->check(kPositive);
  campaign
      ->add_option("--keep-states", c.keep_states_every,
                   "also keep the state of every save point at a multiple of this many time units, each in a "
                   "file of its own in the run folder (JOB.state-STEP.h5), to go on from with `run --from`")
      ->check(kPositive);

  std::string status_path;
  CLI::App* status = app.add_subcommand("status", "Counts and a per-point table from an archive");
  status->add_option("archive", status_path, "campaign archive")->required()->check(CLI::ExistingFile);

  ss::SlimOptions sl;
  CLI::App* slim = app.add_subcommand("slim",
                                      "A campaign archive without its time series and snapshots, for committing "
                                      "beside results; or whether a file holds every planned job done");
  slim->add_option("archive", sl.archive_path, "a campaign archive (with --all-done: a slim copy or an archive)")
      ->required();
  slim->add_option("-o,--output", sl.output_path, "the slim copy (replaced only once the new one is whole)");
  slim->add_flag("--all-done", sl.all_done,
                 "write nothing; exit 0 when the file holds every planned job, done, else 1");
  slim->add_option("--jobs", sl.jobs_path,
                   "with --all-done: the job ids to look for, one a line (- for stdin), in "
                   "place of the file's planned jobs: those of a sweep grown since");

  std::vector<std::string> check_paths;
  CLI::App* check = app.add_subcommand("check",
                                       "Whether HDF5 reads each file whole, within STICKSLIP_CHECK_SECONDS "
                                       "(20) and 1 s per 5 MB; exit 0 if so, else 1 naming each damaged file");
  check->add_option("files", check_paths, "HDF5 files")->required();

  CLI11_PARSE(app, argc, argv);
  try {
    if (*run) return ss::RunCommand(job_path, out_path, overwrite, from_path);
    if (*analyze) return ss::AnalyzeCommand(analyze_path, analyze_out, GivenAnalysisKeys(*analyze, def));
    if (*bench) return ss::BenchCommand(b);
    if (*windows)
      return ss::WindowsCommand(windows_paths, window, window_from, GivenAnalysisKeys(*windows, window_def),
                                windows_csv);
    if (*campaign) return ss::CampaignCommand(c);
    if (*status) return ss::StatusCommand(status_path);
    if (*slim) return ss::SlimCommand(sl);
    if (*check) return ss::CheckCommand(check_paths);
  } catch (const ss::StorageError& e) {
    ss::Log(std::string("stickslip: ") + e.what());
    return ss::kStorageFaultExitCode;
  } catch (const std::exception& e) {
    ss::Log(std::string("stickslip: ") + e.what());
    return 1;
  }
  return 1;
}
