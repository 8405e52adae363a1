// JSON text from users' files and from stored files, parsed with a limit on nesting.
//
// Why the limit: nlohmann's parser is not recursive, but much of what follows a parse is:
// dump() (a message quoting a bad value), diff(), copies. A job or sweep of 100 000 nested
// brackets overflowed the stack in dump() and crashed with SIGSEGV. The parse is refused at
// the first bracket past the limit, so nothing deeper is ever built, let alone walked.
//
// Spec's own: its public headers take and give text (JobFromJsonText, ParseSweepText, ...), so
// no other part sees nlohmann's headers (tests/dependency_fence.py).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace ss {

// The deepest valid input is a sweep whose grid lists cells: sweep, grids, grid, cell list,
// cell, ring — 6 levels. Past this no valid file goes.
constexpr int kMaxJsonDepth = 16;

class JsonTextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A JSON number that is a whole number within Int's range: 2 and 2.0, not 2.5. Without the range
// check, 4294967297 read as an int became 1, and 1e308 became whatever the conversion made of it.
template <typename Int>
std::optional<Int> WholeNumber(const nlohmann::json& v) {
  using Limits = std::numeric_limits<Int>;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u <= static_cast<std::uint64_t>(Limits::max())) return static_cast<Int>(u);
  } else if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    const bool fits =
        i < 0 ? i >= static_cast<std::int64_t>(Limits::min()) : static_cast<std::uint64_t>(i) <= Limits::max();
    if (fits) return static_cast<Int>(i);
  } else if (v.is_number_float()) {
    // Limits::max() + 1 is a power of two, exactly a double; max() itself may not be.
    const double d = v.get<double>(), end = 2.0 * static_cast<double>(Limits::max() / 2 + 1);
    if (std::trunc(d) == d && d >= static_cast<double>(Limits::min()) && d < end) return static_cast<Int>(d);
  }
  return std::nullopt;
}

// Throws JsonTextError "not valid JSON: ..." or "nested deeper than 16 levels ...".
nlohmann::json ParseJsonText(const std::string& text);
// A file's whole text; throws JsonTextError "cannot open" or "cannot read".
std::string ReadTextFile(const std::string& path);

}  // namespace ss
