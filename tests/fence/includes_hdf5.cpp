// A file that includes hdf5.h: it builds only in store/, the part that owns HDF5
// (tests/CMakeLists.txt, "Fences").
#include <hdf5.h>

int main() { return H5open() < 0; }
