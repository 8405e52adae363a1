// The campaign's single archive, always derived from the run store: checked at every start and
// rebuilt from the run files if it is missing, damaged or disagrees with them. Written by the
// master alone (serial HDF5).
#pragma once

#include <map>
#include <string>

#include "analysis/run_statistics.h"
#include "campaign/store/run_store.h"
#include "campaign/spec/sweep.h"

namespace ss {

// Recovers a run store from an archive alone (copied without its run folder): every run becomes
// its own run file again and the campaign's sweep text is restored. Returns the runs imported.
std::size_t ImportArchive(const std::string& archive_path, const RunStore& store);

class Archive {
 public:
  Archive(std::string path, const RunStore& store, const SweepDef& sweep);

  // Makes the archive hold exactly the stored runs. Returns what was done, for the log.
  std::string Synchronize();
  // Copies one newly stored run in and refreshes the seed-aggregated table.
  void Add(const std::string& job_id);

 private:
  bool MatchesStore() const;
  void Rebuild();
  void RememberStatistics(const std::string& job_id, const h5::Group& run);
  void WriteCampaignGroup(h5::Group& root) const;

  std::string path_;
  const RunStore& store_;
  const SweepDef& sweep_;
  std::map<std::string, RunStatistics> stats_;  // per stored run, for the table
  std::map<std::string, std::string> status_;
};

}  // namespace ss
