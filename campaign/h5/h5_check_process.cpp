// The checker process: whole-file checks of HDF5 files that may be damaged, done by a child.
//
// Why a child: HDF5 1.10.8 is not safe on damaged files. The mutation test found byte flips that
// crash it (SIGSEGV in H5HG_read, reading a string attribute through a damaged global heap)
// inside the very check meant to find the damage, so a damaged run file or archive crashed a
// campaign at start-up. A crash cannot be caught in-process (HDF5 holds its lock and its caches
// are left half-updated), so the reading is done by a child, which may die: its death is the
// answer "damaged", and a new child takes the next file.
//
// The child is this same executable (/proc/self/exe), started with STICKSLIP_HDF5_CHECKER set
// to its parent's pid, with a socket as its stdin and stdout. It never reaches main: the static
// initializer below sees the variable and serves checks until its parent closes the socket or
// dies (checked every second, also in the middle of a file), a path a line in, "1" or "0" a line
// out. It is exec'd (posix_spawn), not forked, so it shares nothing
// with an MPI process, whose memory a fork would copy, and it keeps none of the parent's files
// open (an inherited descriptor would keep the parent's HDF5 file locks held). One child serves
// a process for its whole life.
//
// A damaged file can also keep HDF5 busy without crashing it: in a 30 KB run file whose flipped
// bytes gave a float type 15424 bits of precision, HDF5's soft conversion read one dataset for
// 27 s (h5dump alike), so a campaign took a minute to start. A healthy file is read at many MB/s,
// so a child that has not answered within CheckSecondsFor(path) is killed: the file is damaged.
#include "campaign/h5/h5_check_process.h"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "campaign/h5/h5_detail.h"

extern char** environ;

namespace ss::h5::detail {

namespace {

constexpr const char* kCheckerVariable = "STICKSLIP_HDF5_CHECKER";

// The process that started this child (the checker variable's value).
pid_t g_parent = 0;

// Every second, in the child: a parent killed while the child reads a file HDF5 spins on would
// leave the child spinning for ever, as an orphan, since it reads no input until the file is
// done. getppid and _exit are async-signal-safe.
void LeaveIfOrphaned(int) {
  if (::getppid() != g_parent) ::_exit(0);
}

// The child's life: answer checks until the parent goes.
[[noreturn]] void ServeChecks(pid_t parent) {
  const rlimit noCore{0, 0};
  ::setrlimit(RLIMIT_CORE, &noCore);  // a crash here is an answer, not a core dump
  g_parent = parent;
  struct sigaction watch {};
  watch.sa_handler = LeaveIfOrphaned;
  watch.sa_flags = SA_RESTART;  // HDF5's reads go on after the tick
  ::sigaction(SIGALRM, &watch, nullptr);
  const itimerval everySecond{{1, 0}, {1, 0}};
  ::setitimer(ITIMER_REAL, &everySecond, nullptr);
  LeaveIfOrphaned(0);  // the parent may be gone already
  std::string path;
  char c;
  while (::read(STDIN_FILENO, &c, 1) == 1) {
    if (c != '\n') {
      path += c;
      continue;
    }
    const char* answer = ReadsWholeFile(path) ? "1\n" : "0\n";
    if (::write(STDOUT_FILENO, answer, 2) != 2) {
      break;
    }
    path.clear();
  }
  ::_exit(0);
}

// Before main, in every executable that links this file: a checker child never gets further.
[[maybe_unused]] const bool g_isChecker = [] {
  if (const char* parent = std::getenv(kCheckerVariable)) {
    ServeChecks(pid_t(std::atol(parent)));
  }
  return false;
}();

// The parent's end: one child, started on first use and again after it died.
class Checker {
 public:
  ~Checker() { Stop(); }

  // The child's answer: 1 readable, 0 not (or it died reading, or took longer than
  // max_seconds), -1 no child could be started.
  int Check(const std::string& path, double max_seconds) {
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_pid >= 0 && ::waitpid(m_pid, nullptr, WNOHANG) == m_pid)  // killed meanwhile: not by this file
    {
      ::close(m_socket);
      m_pid = -1;
    }
    if (m_pid < 0 && !Start()) {
      return -1;
    }
    const std::string line = path + "\n";
    char answer[2] = {0, 0};
    bool answered = ::send(m_socket, line.data(), line.size(), MSG_NOSIGNAL) == ssize_t(line.size()) &&
                    AnswerCame(max_seconds) && ::recv(m_socket, answer, 2, MSG_WAITALL) == 2;
    if (!answered)  // it died on this file, or is still reading it
    {
      ::kill(m_pid, SIGKILL);
      Stop();
      return 0;
    }
    return answer[0] == '1' ? 1 : 0;
  }

 private:
  // Whether the child's socket has something to read (an answer, or its end) within seconds.
  bool AnswerCame(double seconds) const {
    using Clock = std::chrono::steady_clock;
    const auto deadline = Clock::now() + std::chrono::duration<double>(seconds);
    pollfd socket{m_socket, POLLIN, 0};
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
      const int ready = ::poll(&socket, 1, int(std::max<long long>(left.count(), 0)));
      if (ready > 0) {
        return true;
      }
      if (ready == 0 || errno != EINTR) {
        return false;
      }
    }
  }

  bool Start() {
    int ends[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) {
      return false;
    }
    std::vector<std::string> variables{std::string(kCheckerVariable) + "=" + std::to_string(::getpid())};
    for (char** v = environ; *v != nullptr; ++v) {
      variables.emplace_back(*v);
    }
    std::vector<char*> envp;
    for (std::string& v : variables) {
      envp.push_back(v.data());
    }
    envp.push_back(nullptr);
    char name[] = "stickslip-hdf5-checker";
    char* argv[] = {name, nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, ends[1], STDIN_FILENO);
    posix_spawn_file_actions_adddup2(&actions, ends[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclosefrom_np(&actions, STDERR_FILENO + 1);
    pid_t pid = -1;
    const int spawned = ::posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv, envp.data());
    posix_spawn_file_actions_destroy(&actions);
    ::close(ends[1]);
    if (spawned != 0) {
      ::close(ends[0]);
      return false;
    }
    m_pid = pid;
    m_socket = ends[0];
    return true;
  }

  void Stop() {
    if (m_pid < 0) {
      return;
    }
    ::close(m_socket);  // the child ends at end of input
    ::waitpid(m_pid, nullptr, 0);
    m_pid = -1;
    m_socket = -1;
  }

  std::mutex m_mutex;
  pid_t m_pid = -1;
  int m_socket = -1;
};

}  // namespace

double CheckSecondsFor(const std::string& path) noexcept {
  // 20 s, and 1 s per 5 MB: generous for a loaded shared file system, and a file wrongly called
  // damaged costs a rerun or an archive rebuild, never data. STICKSLIP_CHECK_SECONDS replaces
  // the 20 s (a slower file system, or a test of a stalling file that need not wait so long).
  static const double base = [] {
    const char* text = std::getenv("STICKSLIP_CHECK_SECONDS");
    if (text == nullptr) {
      return 20.0;
    }
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0' || !(value > 0.0) || !std::isfinite(value)) {
      std::fprintf(stderr, "stickslip: STICKSLIP_CHECK_SECONDS=%s is no positive number of seconds: 20 used\n", text);
      return 20.0;
    }
    return value;
  }();
  std::error_code error;
  const auto bytes = std::filesystem::file_size(path, error);
  return base + (error ? 0.0 : double(bytes) / 5e6);
}

bool CheckerReadsWholeFile(const std::string& path, double max_seconds) noexcept {
  static Checker checker;
  const int answer = path.find('\n') == std::string::npos ? checker.Check(path, max_seconds) : -1;
  return answer < 0 ? ReadsWholeFile(path) : answer == 1;  // no child: check here, as before
}

}  // namespace ss::h5::detail
