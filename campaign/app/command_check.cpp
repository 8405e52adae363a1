// stickslip check FILE...: the whole-file check (h5/h5_check_process.cpp) for other programs,
// the Python readers among them, so that the check and its time limit (STICKSLIP_CHECK_SECONDS)
// exist once: exit 0 when HDF5 reads every group, attribute and dataset of every file within
// the limit, else 1, each damaged file named on stderr.
#include <cstdio>

#include "campaign/app/commands.h"
#include "campaign/app/log.h"
#include "campaign/durable/atomic_file.h"
#include "campaign/h5/h5_check_process.h"
#include "campaign/h5/h5file.h"

namespace ss {

int CheckCommand(const std::vector<std::string>& paths) {
  int rc = 0;
  for (const std::string& path : paths) {
    if (!FileExists(path)) {
      Log("stickslip check: " + path + ": no such file");
      rc = 1;
    } else if (!h5::IsReadableHdf5(path)) {
      char limit[32];
      std::snprintf(limit, sizeof limit, "%.0f", h5::detail::CheckSecondsFor(path));
      Log("stickslip check: " + path + " is damaged: HDF5 cannot read it whole (it failed, crashed or took more than " +
          limit + " s)");
      rc = 1;
    }
  }
  return rc;
}

}  // namespace ss
