#include "campaign/app/log.h"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace ss {

namespace {

std::string Pattern(int rank) { return "%Y-%m-%dT%H:%M:%S.%eZ rank " + std::to_string(rank) + " %v"; }

spdlog::logger& Logger() {
  // stderr, unbuffered and thread-safe: rank 0's worker thread logs too.
  static const std::shared_ptr<spdlog::logger> logger = [] {
    auto l = std::make_shared<spdlog::logger>("stickslip", std::make_shared<spdlog::sinks::stderr_sink_mt>());
    l->set_pattern(Pattern(0), spdlog::pattern_time_type::utc);
    l->flush_on(spdlog::level::trace);
    return l;
  }();
  return *logger;
}

}  // namespace

void SetLogRank(int rank) { Logger().set_pattern(Pattern(rank), spdlog::pattern_time_type::utc); }

void Log(const std::string& line) { Logger().info(line); }

void LogProblems(const std::string& heading, const std::vector<std::string>& problems) {
  std::string text = heading;
  for (const std::string& p : problems) text += "\n  " + p;
  Log(text);
}

}  // namespace ss
