#include "campaign/exec/stop_request.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <initializer_list>

namespace ss {

namespace {

std::atomic<int> g_signals{0};

void OnSignal(int signal) {
  if (g_signals.fetch_add(1) >= 1) _exit(128 + signal);
  const char message[] = "stickslip: stop requested; saving at the next save point (signal again to quit now)\n";
  [[maybe_unused]] ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
}

}  // namespace

void InstallStopHandlers() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  for (int signal : {SIGTERM, SIGINT, SIGUSR1}) sigaction(signal, &action, nullptr);
}

bool StopRequested() { return g_signals.load() > 0; }
void RequestStop() { g_signals.fetch_add(1); }
void ClearStopRequests() { g_signals.store(0); }

}  // namespace ss
