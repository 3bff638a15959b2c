// Reading JSON files for specs and scenarios: unreadable files, syntax errors
// and duplicate keys (which nlohmann would silently collapse to the last
// one) are reported as InputError naming the file.
#pragma once
#include <string>
#include <nlohmann/json.hpp>
#include "spec/spec.hpp"

namespace trajgen {

// Input limits (docs/spec.md): bigger files are refused before they are
// read; deeper nesting is refused while parsing.
constexpr std::size_t kMaxJsonFileBytes = std::size_t{16} << 20;
constexpr std::size_t kMaxJsonDepth = 64;

// Duplicate keys are refused with their full path from the root:
// "<origin>: obstacles[3].center: duplicate key \"center\"".
nlohmann::json parse_json_text(const std::string& text, const std::string& origin);
// A directory, an unreadable file or one over kMaxJsonFileBytes is refused.
nlohmann::json read_json_file(const std::string& path);

// Runs parse(json) on the file's contents, prefixing any InputError with
// the file path so a user of a folder of scenarios knows which one is bad.
template <class Parse>
auto load_json_with(const std::string& path, Parse parse) -> decltype(parse(nlohmann::json())) {
  const nlohmann::json j = read_json_file(path);
  try {
    return parse(j);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace trajgen
