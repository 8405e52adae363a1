// JSON text from users' files and from stored files, parsed with a limit on nesting.
//
// Why the limit: nlohmann's parser is not recursive, but much of what follows a parse is:
// dump() (a message quoting a bad value), diff(), copies. A job or sweep of 100 000 nested
// brackets overflowed the stack in dump() and crashed with SIGSEGV. The parse is refused at
// the first bracket past the limit, so nothing deeper is ever built, let alone walked.
#pragma once

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace ss {

// The deepest valid input is a sweep whose grid lists cells: sweep, grids, grid, cell list,
// cell, ring — 6 levels. Past this no valid file goes.
constexpr int kMaxJsonDepth = 16;

class JsonTextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws JsonTextError "not valid JSON: ..." or "nested deeper than 16 levels ...".
nlohmann::json ParseJsonText(const std::string& text);
// A file's whole text; throws JsonTextError "cannot open" or "cannot read".
std::string ReadTextFile(const std::string& path);

}  // namespace ss
