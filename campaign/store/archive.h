// The campaign's single archive, always derived from the run store: checked at every start and
// rebuilt from the run files if it is missing, damaged or disagrees with them. Written by the
// master alone (serial HDF5).
//
// Why the table is not rewritten with every run: HDF5 never gives back the space of a removed
// object, so replacing /campaign/table at each stored run grew the archive by the table's size
// every time (about 4 KB then; the pooled PDFs make it larger). Runs are copied in as they are
// stored; the table is written when the archive is rebuilt, when a campaign session ends or
// stops, and at start-up when it does not show the stored runs (after a kill).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "analysis/run_statistics.h"
#include "campaign/spec/sweep.h"
#include "campaign/store/run_store.h"

namespace ss {

// Recovers a run store from an archive alone (copied without its run folder): every run becomes
// its own run file again and the campaign's sweep text is restored. Returns the runs imported.
std::size_t ImportArchive(const std::string& archive_path, const RunStore& store);

class Archive {
 public:
  Archive(std::string path, const RunStore& store, const SweepDef& sweep);

  // Makes the archive hold exactly `runs`, the store's (RunStore::StoredRuns, scanned once by
  // the caller), with a table that shows them. Returns what was done, for the log.
  std::string Synchronize(const std::vector<StoredRun>& runs);
  // Copies one newly stored run in; the table waits for WriteTable.
  void Add(const std::string& job_id);
  // Rewrites /campaign/table unless it already shows the archive's runs.
  void WriteTable();

 private:
  bool Matches(const std::vector<StoredRun>& runs) const;
  // Opens the archive for writing and applies `change`; any failure throws StorageError.
  void Update(const std::function<void(h5::Group& root)>& change);
  void Rebuild(const std::vector<StoredRun>& runs);
  void RememberStatistics(const std::string& job_id, const h5::Group& run);
  std::string RunsHash() const;
  void WriteCampaignGroup(h5::Group& root);
  void WriteTableGroup(h5::Group& campaign);

  std::string path_;
  const RunStore& store_;
  const SweepDef& sweep_;
  std::map<std::string, RunStatistics> stats_;  // per stored run, for the table
  std::map<std::string, RunStatus> status_;
  std::string table_hash_;  // RunsHash() of the runs the archive's table shows
  std::string last_added_;  // the run Add copied in last
};

}  // namespace ss
