// The subcommands of the one executable, each in its own file.
#pragma once

#include <string>

#include "analysis/analysis_settings.h"

namespace ss {

int RunCommand(const std::string& job_path, const std::string& out_path, bool overwrite);
int AnalyzeCommand(const std::string& path, const AnalysisDef& def);
int BenchCommand(long long steps, long long chunk, bool scaling, bool save_points);
struct CampaignOptions {
  std::string sweep_path, archive_path;
  bool retry_failed = false, dry_run = false;
  double checkpoint_seconds = 600;
};
int CampaignCommand(const CampaignOptions& options);
int StatusCommand(const std::string& archive_path);

}  // namespace ss
