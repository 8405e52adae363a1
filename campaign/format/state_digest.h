// A checksum of a run's saved state, stored in its checkpoint and checked when it is read.
//
// Why: HDF5's default (oldest) file format checksums nothing, so a flipped bit in a checkpoint's
// grain positions or impulses read back without complaint, and the run resumed from a state it
// never had: a resumed run no longer bit-identical, and no one told. With the digest, any change
// to what was saved refuses the checkpoint, and the run falls back to the one before or starts
// over, as for a truncated file.
#pragma once

#include <string>

#include "core/run_state.h"

namespace ss {

// 16 hex digits: FNV-1a 64 over every value of the state, in a fixed order.
std::string StateDigest(const RunState& state);

}  // namespace ss
