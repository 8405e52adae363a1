// A file that includes mpi.h: it builds only in exec/, the part that owns MPI
// (tests/CMakeLists.txt, "Fences").
#include <mpi.h>

int main() { return MPI_Init(nullptr, nullptr); }
