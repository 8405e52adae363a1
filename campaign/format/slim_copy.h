// A slim copy of a campaign archive: the archive without each run's series and snapshots, small
// enough to commit beside a study's results (a paper-cell run of 2.5 revolutions takes about
// 0.9 MB of an archive and 33 kB of its slim copy). Its planned jobs, constants and every run's
// attributes and analysis stay; its per-point table is built again from the runs' stored
// analysis, as a campaign reusing them builds it, so a copy of a copy has the table's current
// columns (an archive's table may predate some). A run analysed before the force's rise in its
// sticks (analysis/stick_rise.h) was stored in its analysis gets it in kStickRise, since that
// needs the series. The readers take it as
// they take the archive; `campaign` refuses to write to it (IsSlimCopy) and takes its done runs
// with --reuse, without their series. Its runs' content digests still describe the series.
#pragma once

#include <string>
#include <vector>

namespace ss {

// The root attributes that make a slim copy: the archive's file name, and what was dropped.
constexpr const char* kSlimOf = "slim_of";
constexpr const char* kSlimDropped = "slim_dropped";
// Per run: a row (slope / (K omega / r), R^2) per stick of at least 3 samples, from the series.
constexpr const char* kStickRise = "stick_rise";

// Writes the slim copy of the campaign archive `archive_path` to `slim_path` under a temporary
// name, moved over slim_path only when whole, so a failure never damages a copy already there.
// Throws naming the file when the archive cannot be read whole, is of an unknown format or is no
// campaign archive; StorageError when the copy cannot be written.
void WriteSlimCopy(const std::string& archive_path, const std::string& slim_path);

// Whether the campaign file (an archive or a slim copy) holds every job of `job_ids`, or when it
// is empty every job its campaign planned, as a done run. False for a file that is no campaign's;
// throws naming the file when it is missing, cannot be read whole or is of an unknown format.
bool HoldsEveryJobDone(const std::string& path, const std::vector<std::string>& job_ids);

}  // namespace ss
