#pragma once
// The whole-file check of a file that may be damaged, done in the checker process
// (h5_check_process.cpp), because HDF5 itself may crash or stall on such a file.
#include <string>

namespace ss::h5::detail {

// ReadsWholeFile(path) in the checker process; false if it crashed there or had not answered
// after max_seconds.
bool CheckerReadsWholeFile(const std::string& path, double max_seconds) noexcept;

// The time a whole-file check of path may take before the file counts as damaged.
double CheckSecondsFor(const std::string& path) noexcept;

}  // namespace ss::h5::detail
