// LD_PRELOAD shim for the shared_fs test: flock() fails for every file, as on a file system that
// cannot lock: with ENOSYS as on Lustre mounted without -o flock, or with ENOLCK
// (FLOCK_ERRNO=ENOLCK) as on NFS without its lock service. HDF5 locks with flock() too.
#include <cerrno>
#include <cstdlib>
#include <cstring>

extern "C" int flock(int, int) {
  const char* name = std::getenv("FLOCK_ERRNO");
  errno = name && std::strcmp(name, "ENOLCK") == 0 ? ENOLCK : ENOSYS;
  return -1;
}
