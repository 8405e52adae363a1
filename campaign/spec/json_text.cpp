#include "campaign/spec/json_text.h"

#include <fstream>
#include <sstream>

namespace ss {

using json = nlohmann::json;

json ParseJsonText(const std::string& text) {
  // The callback sees each value as it starts; `depth` counts the containers around it.
  const json::parser_callback_t limit = [](int depth, json::parse_event_t event, json&) {
    const bool opens = event == json::parse_event_t::object_start || event == json::parse_event_t::array_start;
    if (opens && depth >= kMaxJsonDepth)
      throw JsonTextError("nested deeper than " + std::to_string(kMaxJsonDepth) +
                          " levels (no valid file needs more than 6); refused before reading further");
    return true;
  };
  try {
    return json::parse(text, limit);
  } catch (const json::parse_error& e) {
    throw JsonTextError(std::string("not valid JSON: ") + e.what());
  }
}

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw JsonTextError("cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw JsonTextError("cannot read");
  return text.str();
}

}  // namespace ss
