#include "campaign/spec/job_message.h"

#include "campaign/spec/json_values.h"

namespace ss {

using json = nlohmann::json;

std::string JobMessageText(const JobMessage& message) {
  const json text = {{"analysis", AnalysisToJson(message.analysis)},
                     {"checkpoint_seconds", message.checkpoint_seconds},
                     {"keep_states_every", message.keep_states_every},
                     {"job", CanonicalJson(message.job)}};
  return text.dump();
}

JobMessage ParseJobMessage(const std::string& text) {
  const json parsed = json::parse(text);
  JobMessage message;
  message.job = JobFromJson(parsed.at("job"));
  std::vector<std::string> problems;  // none: the master sends what it parsed
  message.analysis = AnalysisFromJson(parsed.at("analysis"), problems);
  message.checkpoint_seconds = parsed.at("checkpoint_seconds");
  message.keep_states_every = parsed.at("keep_states_every");
  return message;
}

}  // namespace ss
