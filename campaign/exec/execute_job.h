// One job on one rank, as a campaign runs it: from its newest good checkpoint if it has one,
// its run file stored atomically, its checkpoints removed once the file is there.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "campaign/exec/scheduler.h"
#include "campaign/store/run_store.h"

namespace ss {

// The stored status, or nothing after a stop request (the state is saved in its checkpoint).
// A job that throws is stored with status failed and the exception's text as its reason; a
// StorageError (its checkpoint or run file could not be written) is thrown on, nothing stored.
// `log` takes the job's checkpoint problems and resumptions.
std::optional<RunStatus> ExecuteJob(const JobDef& job, const ScheduleDef& def, const RunStore& store, int rank,
                                    const std::function<void(double fraction)>& progress,
                                    const std::function<void(const std::string&)>& log);

}  // namespace ss
