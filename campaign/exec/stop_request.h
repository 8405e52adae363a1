// SIGTERM, SIGINT and SIGUSR1 ask the process to stop cleanly: runs save a checkpoint at their
// next save point and the campaign exits. A second signal exits at once; what is stored is safe
// because every file is written under a temporary name and renamed whole.
#pragma once

namespace ss {

void InstallStopHandlers();
bool StopRequested();
void RequestStop();        // as if a signal came (tests)
void ClearStopRequests();  // tests only

constexpr int kInterruptedExitCode = 3;  // stopped on request; the same command resumes

}  // namespace ss
