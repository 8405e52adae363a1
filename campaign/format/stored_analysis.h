// A stored run analysed again from its series: the orchestration between the run file's layout
// and the pure functions of analysis/ (AnalyzeRun and the per-stick statistics), which do the
// computing. The run file's writer stores its statistics through it.
#pragma once

#include "analysis/analysis_settings.h"
#include "analysis/run_statistics.h"
#include "campaign/h5/h5file.h"
#include "core/job.h"

namespace ss {

// The spring's pull on a stuck intruder, m g per time unit: the rate a stick's force rise is
// measured against (analysis/stick_rise.h).
double StuckForceRate(const JobDef& job);
// Analyses a stored run's series without writing anything.
RunStatistics AnalyzeSeries(const h5::Group& run, const AnalysisDef& def);
// Analyses a stored run's series and stores the result next to it, with a new content digest.
RunStatistics AnalyzeStoredRun(h5::Group& run, const AnalysisDef& def);
// The statistics a point table is built from (format/point_table.h): the run's series analysed
// under def when it has them, else its stored analysis (a run from a slim copy). One rule for
// an archive's table and a slim copy's, so a slim copy's table is what a campaign reusing its
// runs would write.
RunStatistics StatisticsForTable(const h5::Group& run, const AnalysisDef& def);

}  // namespace ss
