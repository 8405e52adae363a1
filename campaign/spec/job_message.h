// What the master sends a worker with each job (transport Tag::kJob): the job and the campaign
// settings its run follows, as one JSON text.
#pragma once

#include <string>

#include "analysis/analysis_settings.h"
#include "core/job.h"

namespace ss {

struct JobMessage {
  JobDef job;
  AnalysisDef analysis;
  double checkpoint_seconds = 600;  // as exec's ScheduleDef
  double keep_states_every = 0.0;
};

std::string JobMessageText(const JobMessage& message);
// The master sends only what it parsed and validated: throws on anything else.
JobMessage ParseJobMessage(const std::string& text);

}  // namespace ss
